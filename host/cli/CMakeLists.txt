# The `chartoon` command: render (images, videos), pose, profile, validate, plugins, formats, channels, map, insert, library, sample, op, ops, bench, play (the Face Player, headless), send (files as live packets), express and expressions (expressions played on a face), contact-sheet (faces × expressions in one image), lipsync (mouth shapes, or speech recognised, into mouth motion), export-web (a folder that plays a face in a browser).
add_executable(chartoon
  main.cpp
  cli_support.cpp
  render_command.cpp
  pose_command.cpp
  profile_command.cpp
  validate_command.cpp
  plugins_command.cpp
  channels_command.cpp
  map_command.cpp
  mapped_source.cpp
  insert_command.cpp
  animation_commands.cpp
  bench_command.cpp
  bench_live.cpp
  bench_score.cpp
  play_command.cpp
  send_command.cpp
  express_command.cpp
  contact_sheet_command.cpp
  lipsync_command.cpp
  export_web_command.cpp)
target_link_libraries(chartoon PRIVATE chartoon-player chartoon-websocket chartoon-mapping chartoon-score-view chartoon-sheets chartoon-speech chartoon-core chartoon-sdk CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::CAIRO chartoon_warnings)
target_compile_definitions(chartoon PRIVATE CHARTOON_VERSION="${PROJECT_VERSION}")
# Where export-web finds the web player when chartoon is run from the build tree: the browser
# build's output (scripts/build-web.sh; docs/web.md).
set(CHARTOON_WEB_DIST_DIR ${PROJECT_SOURCE_DIR}/build-web/dist CACHE PATH "The web build's dist folder, for chartoon export-web")
target_compile_definitions(chartoon PRIVATE CHARTOON_WEB_DIST_DIR="${CHARTOON_WEB_DIST_DIR}")
install(TARGETS chartoon RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
