# The web player (docs/web.md): the SDK's reading and posing and the first-party plugins in one WebAssembly module, with the page's JavaScript player, written to dist/ for `chartoon export-web`.
get_property(builtin GLOBAL PROPERTY CHARTOON_BUILTIN_PLUGINS)
add_executable(chartoon-web src/canvas_commands.cpp src/web_player.cpp src/bindings.cpp)
target_link_libraries(chartoon-web PRIVATE chartoon-sdk ${builtin} chartoon_warnings)
set(CHARTOON_WEB_DIST ${CMAKE_BINARY_DIR}/dist)
# An ES module the page imports; memory grows with the face; no threads (a page would need
# cross-origin isolation for them); the module's file system holds the files the page fetched.
target_link_options(chartoon-web PRIVATE
  -lembind -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createChartoonModule
  -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web,node -sEXPORTED_RUNTIME_METHODS=FS
  -sFILESYSTEM=1 -sDYNAMIC_EXECUTION=0)
set_target_properties(chartoon-web PROPERTIES
  OUTPUT_NAME chartoon-engine SUFFIX ".mjs"
  RUNTIME_OUTPUT_DIRECTORY ${CHARTOON_WEB_DIST})
# The page's own files beside the module, copied again whenever they change.
set(page_outputs)
foreach(f js/chartoon-player.js js/canvas-replay.js page/index.html)
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${CHARTOON_WEB_DIST}/${n}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${CHARTOON_WEB_DIST}/${n}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND page_outputs ${CHARTOON_WEB_DIST}/${n})
endforeach()
add_custom_target(chartoon-web-page ALL DEPENDS ${page_outputs})
