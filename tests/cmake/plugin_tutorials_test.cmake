# Driver for the plugin-tutorials test (cmake -P): takes the code of each tutorial out of
# docs/plugins.md (fenced blocks whose info string names a file: ```cpp file=star/star.cpp),
# builds each tutorial against the installed SDK, and checks what the page says they do.
foreach(v BUILD_DIR DOC WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "${v} is not set")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

include(${CMAKE_CURRENT_LIST_DIR}/script_support.cmake)

# The tutorials' files, as the page shows them.
file(STRINGS ${DOC} lines)
set(current "")
set(count 0)
foreach(line IN LISTS lines)
  if(current STREQUAL "")
    if(line MATCHES "^```[a-z]+ file=([^ ]+)$")
      set(current ${CMAKE_MATCH_1})
      set(body "")
    endif()
  elseif(line STREQUAL "```")
    file(WRITE ${WORK_DIR}/tutorials/${current} "${body}")
    math(EXPR count "${count} + 1")
    set(current "")
  else()
    string(APPEND body "${line}\n")
  endif()
endforeach()
if(NOT count EQUAL 4)
  message(FATAL_ERROR "expected the 4 files of the two tutorials in ${DOC}, found ${count}")
endif()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
set(plugins ${WORK_DIR}/plugins)
foreach(t star hold)
  run(${CMAKE_COMMAND} -S ${WORK_DIR}/tutorials/${t} -B ${WORK_DIR}/build-${t} -DCMAKE_PREFIX_PATH=${prefix}
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_LIBRARY_OUTPUT_DIRECTORY=${plugins})
  run(${CMAKE_COMMAND} --build ${WORK_DIR}/build-${t})
endforeach()
set(chartoon ${CMAKE_COMMAND} -E env CHARTOON_PLUGIN_PATH=${plugins} ${prefix}/bin/chartoon)

run(${chartoon} plugins)
expect("${out}" "tutorial.star 1.0" "`chartoon plugins`")
expect("${out}" "component type tutorial.star v1" "`chartoon plugins`")
expect("${out}" "tutorial.hold 1.0" "`chartoon plugins`")
string(FIND "${out}" "Rejected" rejected)
if(NOT rejected EQUAL -1)
  message(FATAL_ERROR "a plugin was rejected:\n${out}")
endif()

# The star of the page, in a face: it validates, renders, and its check speaks.
file(WRITE ${WORK_DIR}/star.ctface [=[<chartoon-face format="1" width="100" height="100" background="#ffffff">
  <parameters><parameter id="grow" min="0" neutral="0" max="1"/></parameters>
  <components>
    <component type="tutorial.star" id="star" spikes="6">
      <points>
        <point kind="frozen" x="50" y="50"/>
        <point kind="master" x="50" y="20"><y param="grow" at-min="20" at-max="5"/></point>
      </points>
    </component>
  </components>
</chartoon-face>
]=])
run(${chartoon} validate ${WORK_DIR}/star.ctface)
run(${chartoon} render ${WORK_DIR}/star.ctface --set grow=1 -o ${WORK_DIR}/star.png)
if(NOT EXISTS ${WORK_DIR}/star.png)
  message(FATAL_ERROR "the installed chartoon did not render the star")
endif()
file(READ ${WORK_DIR}/star.ctface face)
string(REPLACE "spikes=\"6\"" "spikes=\"2\"" face "${face}")
file(WRITE ${WORK_DIR}/bad-star.ctface "${face}")
execute_process(COMMAND ${chartoon} validate ${WORK_DIR}/bad-star.ctface RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "a star of 2 spikes validated")
endif()
expect("${out}${err}" "bad-star.ctface:4: star 'star': spikes must be from 3 to 50" "validate of a 2-spike star")

# hold, on the page's example: x (0,0)→(4,4) held from 1 to 3.
file(WRITE ${WORK_DIR}/ramp.ctanim [=[<chartoon-animation format="1">
  <channel param="x"><knot t="0" v="0"/><knot t="4" v="4"/></channel>
</chartoon-animation>
]=])
run(${chartoon} op hold ${WORK_DIR}/ramp.ctanim --from 1 --to 3 -o ${WORK_DIR}/held.ctanim)
file(READ ${WORK_DIR}/held.ctanim held)
string(REGEX REPLACE "[ \n]+" " " held "${held}")
expect("${held}" "<knot t=\"0\" v=\"0\"/> <knot t=\"1\" v=\"1\"/> <knot t=\"3\" v=\"1\"/> <knot t=\"3\" v=\"3\"/> <knot t=\"4\" v=\"4\"/>" "hold from 1 to 3")
run(${chartoon} op hold ${WORK_DIR}/ramp.ctanim --from 1 --to 3 --arg release=0.5 -o ${WORK_DIR}/released.ctanim)
file(READ ${WORK_DIR}/released.ctanim held)
string(REGEX REPLACE "[ \n]+" " " held "${held}")
expect("${held}" "<knot t=\"0\" v=\"0\"/> <knot t=\"1\" v=\"1\"/> <knot t=\"3\" v=\"1\"/> <knot t=\"3.5\" v=\"3.5\"/> <knot t=\"4\" v=\"4\"/>" "hold with release=0.5")
# Its schema is checked by the host: a release out of its range is refused.
execute_process(COMMAND ${chartoon} op hold ${WORK_DIR}/ramp.ctanim --arg release=100 -o ${WORK_DIR}/no.ctanim
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "hold took a release of 100 s")
endif()
expect("${err}" "argument 'release' must be from 0 to 60" "hold with release=100")
message(STATUS "both tutorials of ${DOC} built against the installed SDK and did what the page says")
