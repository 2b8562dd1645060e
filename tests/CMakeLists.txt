# CharToon's tests: Catch2 suites run through CTest, test-only plugins, golden images and the out-of-tree plugin build.
find_package(Catch2 2 REQUIRED)
include(Catch)

# One compiled Catch2 main shared by every suite (the single header is slow to compile).
add_library(chartoon-test-support STATIC support/test_support.cpp)
target_include_directories(chartoon-test-support PUBLIC support)
target_link_libraries(chartoon-test-support PUBLIC chartoon-sdk PRIVATE chartoon_warnings)
add_library(chartoon-test-main STATIC support/catch_main.cpp)
target_link_libraries(chartoon-test-main PUBLIC Catch2::Catch2 chartoon-test-support)
target_compile_definitions(chartoon-test-support PUBLIC
  CHARTOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CHARTOON_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CHARTOON_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  CHARTOON_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  CHARTOON_BAD_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/bad-plugins"
  CHARTOON_CLI="$<TARGET_FILE:chartoon>"
  CHARTOON_REALDATA_DIR="${PROJECT_SOURCE_DIR}/../shared/realdata")

# Every test carries a label (README, "Tests"): quick (a Catch2 case, the default), slow (one
# tagged [slow]: real speech recognition, real players and senders), gui, web, fuzz.
# `ctest -L quick` is what to run while working.
function(chartoon_add_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE chartoon-test-main chartoon_warnings)
  catch_discover_tests(${name} TEST_PREFIX "${name}: " TEST_SPEC "~[slow]" PROPERTIES LABELS quick)
  catch_discover_tests(${name} TEST_PREFIX "${name}: " TEST_SPEC "[slow]" PROPERTIES LABELS slow)
endfunction()

add_subdirectory(plugins)

chartoon_add_test_suite(sdk-tests
  unit/geometry_tests.cpp
  unit/parameter_tests.cpp
  unit/contour_tests.cpp
  unit/xml_tests.cpp
  unit/number_chars_tests.cpp)

chartoon_add_test_suite(model-tests
  unit/point_kind_tests.cpp
  unit/component_pose_tests.cpp
  unit/behaviour_tests.cpp
  unit/face_file_tests.cpp
  unit/malformed_file_tests.cpp
  unit/semantics_tests.cpp)
target_link_libraries(model-tests PRIVATE chartoon-core)

chartoon_add_test_suite(structure-tests
  unit/skeleton_tests.cpp
  unit/composite_tests.cpp
  unit/part_tests.cpp)
target_link_libraries(structure-tests PRIVATE chartoon-core)

chartoon_add_test_suite(core-tests
  unit/core_command_tests.cpp
  unit/test_mode_tests.cpp)
target_link_libraries(core-tests PRIVATE chartoon-core)

chartoon_add_test_suite(contract-tests unit/contract_tests.cpp)
target_link_libraries(contract-tests PRIVATE chartoon-core)
add_dependencies(contract-tests chartoon-test-plugins)

chartoon_add_test_suite(format-tests
  unit/format_tests.cpp
  unit/face_parameter_format_tests.cpp
  unit/label_format_tests.cpp)

chartoon_add_test_suite(live2d-tests unit/live2d_tests.cpp)

# Lottie files played by rlottie (librlottie-dev), frame by frame against CharToon's own Cairo frames.
find_package(rlottie REQUIRED)
chartoon_add_test_suite(lottie-tests unit/lottie_tests.cpp)
target_link_libraries(lottie-tests PRIVATE chartoon-player rlottie::rlottie nlohmann_json::nlohmann_json)

chartoon_add_test_suite(mapping-tests unit/mapping_tests.cpp)
target_link_libraries(mapping-tests PRIVATE chartoon-mapping chartoon-player)

chartoon_add_test_suite(animation-tests
  unit/animation_tests.cpp
  unit/operator_tests.cpp
  unit/score_tests.cpp
  unit/score_view_tests.cpp
  unit/expression_tests.cpp
  unit/lipsync_tests.cpp)
target_link_libraries(animation-tests PRIVATE chartoon-core chartoon-score-view)

chartoon_add_test_suite(repertoire-tests unit/repertoire_tests.cpp unit/production_tests.cpp)
target_link_libraries(repertoire-tests PRIVATE chartoon-sheets chartoon-core chartoon-player)

pkg_check_modules(ESPEAK REQUIRED IMPORTED_TARGET espeak-ng)
pkg_check_modules(TEST_SNDFILE REQUIRED IMPORTED_TARGET sndfile)
chartoon_add_test_suite(speech-tests unit/speech_tests.cpp)
target_link_libraries(speech-tests PRIVATE chartoon-speech chartoon-core PkgConfig::ESPEAK PkgConfig::TEST_SNDFILE)

chartoon_add_test_suite(live-tests unit/live_protocol_tests.cpp unit/live_input_tests.cpp unit/scene_tests.cpp)
target_link_libraries(live-tests PRIVATE chartoon-player ZLIB::ZLIB)

chartoon_add_test_suite(websocket-tests unit/websocket_tests.cpp)
target_link_libraries(websocket-tests PRIVATE chartoon-websocket)

chartoon_add_test_suite(player-tests unit/player_tests.cpp)
target_link_libraries(player-tests PRIVATE chartoon-player)

chartoon_add_test_suite(render-tests
  unit/golden_tests.cpp
  unit/frame_damage_tests.cpp
  unit/svg_tests.cpp)

chartoon_add_test_suite(plugin-tests unit/plugin_loading_tests.cpp unit/builtin_plugin_tests.cpp
  plugins/builtin_good.cpp plugins/builtin_bad.cpp)
add_dependencies(plugin-tests chartoon-test-plugins)
# Linked in, as the browser build links its plugins (chartoon/plugin.hpp).
set_source_files_properties(plugins/builtin_good.cpp plugins/builtin_bad.cpp PROPERTIES COMPILE_DEFINITIONS CHARTOON_STATIC_PLUGINS)

chartoon_add_test_suite(cli-tests unit/cli_tests.cpp unit/limits_tests.cpp)
target_link_libraries(cli-tests PRIVATE nlohmann_json::nlohmann_json chartoon-player ZLIB::ZLIB)
add_dependencies(cli-tests chartoon chartoon-test-plugins)

# Every suite needs the first-party plugins built.
set(CHARTOON_FIRST_PARTY_PLUGINS chartoon-polyline chartoon-polygon chartoon-ellipse chartoon-image
  chartoon-point-skeleton chartoon-edge-skeleton chartoon-composite chartoon-operators chartoon-formats-native
  chartoon-formats-trackers chartoon-formats-lipsync chartoon-formats-live2d chartoon-formats-images chartoon-formats-video chartoon-formats-lottie
  chartoon-live-ascii chartoon-live-trackers chartoon-live-vmc)
foreach(suite model-tests structure-tests core-tests contract-tests format-tests live2d-tests lottie-tests mapping-tests animation-tests live-tests player-tests render-tests plugin-tests cli-tests)
  add_dependencies(${suite} ${CHARTOON_FIRST_PARTY_PLUGINS})
endforeach()

# Installs the build into a scratch prefix, builds tests/out-of-tree-plugin against the
# installed SDK with find_package(CharToon), and has the installed command load it.
add_test(NAME out-of-tree-plugin
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DPLUGIN_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/out-of-tree-plugin
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/out-of-tree
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/out_of_tree_plugin_test.cmake)
set_tests_properties(out-of-tree-plugin PROPERTIES TIMEOUT 600 LABELS slow)

# No binary, built or installed, loads libraries from the working directory.
add_test(NAME runpath
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/runpath
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/runpath_test.cmake)
set_tests_properties(runpath PROPERTIES TIMEOUT 300 LABELS quick)

# The tutorials of docs/plugins.md, taken from the page, built against the installed SDK and
# run: the documentation cannot drift from what works.
add_test(NAME plugin-tutorials
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DDOC=${PROJECT_SOURCE_DIR}/docs/plugins.md
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/plugin-tutorials
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/plugin_tutorials_test.cmake)
set_tests_properties(plugin-tutorials PROPERTIES TIMEOUT 600 LABELS slow)

# The studio driven as a person would, in a real window on a virtual display.
add_executable(studio-tests gui/studio_gui_main.cpp gui/studio_gui_tests.cpp gui/score_gui_tests.cpp)
target_link_libraries(studio-tests PRIVATE chartoon-studio-ui chartoon-test-support Catch2::Catch2 chartoon_warnings)
add_dependencies(studio-tests ${CHARTOON_FIRST_PARTY_PLUGINS})
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME studio-gui COMMAND ${XVFB_RUN} -a -s "-screen 0 1400x900x24" $<TARGET_FILE:studio-tests>)
set_tests_properties(studio-gui PROPERTIES TIMEOUT 300 LABELS gui
  ENVIRONMENT "HOME=${CMAKE_CURRENT_BINARY_DIR}/gui-home;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/gui-home/data;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/gui-home/config;NO_AT_BRIDGE=1")
# The player window on a virtual display.
add_executable(player-gui-tests gui/player_gui_tests.cpp)
target_link_libraries(player-gui-tests PRIVATE chartoon-player-ui chartoon-test-support Catch2::Catch2 chartoon_warnings)
add_dependencies(player-gui-tests ${CHARTOON_FIRST_PARTY_PLUGINS})
add_test(NAME player-gui COMMAND ${XVFB_RUN} -a -s "-screen 0 1400x900x24" $<TARGET_FILE:player-gui-tests>)
set_tests_properties(player-gui PROPERTIES TIMEOUT 300 LABELS gui
  ENVIRONMENT "HOME=${CMAKE_CURRENT_BINARY_DIR}/gui-home;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/gui-home/config;NO_AT_BRIDGE=1")
add_subdirectory(fuzz)

# The web player (docs/web.md, "Tests"): the browser build (build-web/dist, from
# scripts/build-web.sh) under Node and in Debian's chromium, exported and compared by this
# build's chartoon. Without the web build, node or chromium, these fail and say which.
find_program(NODE node REQUIRED)
set(web_tests ${PROJECT_SOURCE_DIR}/web/tests)
set(web_face ${PROJECT_SOURCE_DIR}/repertoire/faces/default.ctface)
set(web_motion ${PROJECT_SOURCE_DIR}/repertoire/animations/default.ctanim)
add_test(NAME web-engine COMMAND ${NODE} ${web_tests}/engine.mjs --dist ${CHARTOON_WEB_DIST_DIR}
  --chartoon $<TARGET_FILE:chartoon> --repertoire ${PROJECT_SOURCE_DIR}/repertoire)
# The element as a web developer meets it (docs/web.md, "The element"): its shadow root and
# parts, its life cycle, its accessibility, lottie-web's API and the package, still frames.
foreach(t frames live broken element lifecycle a11y api still)
  add_test(NAME web-${t} COMMAND ${NODE} ${web_tests}/${t}.mjs --chartoon $<TARGET_FILE:chartoon>
    --face ${web_face} --motion ${web_motion} --work ${CMAKE_CURRENT_BINARY_DIR}/output/web-${t})
endforeach()
# A face lip-synced to Papagayo's example, with its sound (the real data beside the project).
set(papagayo ${PROJECT_SOURCE_DIR}/../shared/realdata/papagayo-pgo)
add_test(NAME web-sound COMMAND ${NODE} ${web_tests}/sound.mjs --chartoon $<TARGET_FILE:chartoon> --face ${web_face}
  --labels ${papagayo}/example1.pgo --audio ${papagayo}/example1.wav --work ${CMAKE_CURRENT_BINARY_DIR}/output/web-sound)
set_tests_properties(web-engine web-frames web-live web-broken web-sound web-element web-lifecycle web-a11y web-api web-still PROPERTIES TIMEOUT 240 LABELS web
  ENVIRONMENT "CHARTOON_WEB_DIR=${CHARTOON_WEB_DIST_DIR};HOME=${CMAKE_CURRENT_BINARY_DIR}/web-home")

# VMC written by another program's OSC encoder (osc-min, from tests/senders' lock file, which
# scripts/setup.sh installs) into `chartoon play --live vmc` (docs/live-protocol.md, "Tests").
add_test(NAME live-vmc-osc-min COMMAND ${NODE} ${PROJECT_SOURCE_DIR}/tests/senders/vmc.mjs --chartoon $<TARGET_FILE:chartoon>
  --repertoire ${PROJECT_SOURCE_DIR}/repertoire --work ${CMAKE_CURRENT_BINARY_DIR}/output/live-vmc-osc-min)
set_tests_properties(live-vmc-osc-min PROPERTIES TIMEOUT 120 LABELS web)
