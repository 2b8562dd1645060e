# The `chartoon` command: render (images, videos), pose, profile, validate, plugins, formats, channels, map, insert, library, sample, op, ops, bench, play (the Face Player, headless), send (files as live packets), express and expressions (expressions played on a face), contact-sheet (faces × expressions in one image), lipsync (mouth shapes, or speech recognised, into mouth motion).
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
  lipsync_command.cpp)
target_link_libraries(chartoon PRIVATE chartoon-player chartoon-mapping chartoon-score-view chartoon-sheets chartoon-speech chartoon-core chartoon-sdk CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::CAIRO chartoon_warnings)
target_compile_definitions(chartoon PRIVATE CHARTOON_VERSION="${PROJECT_VERSION}")
install(TARGETS chartoon RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
