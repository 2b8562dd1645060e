# chartoon-player: the Face Player's window — a scene (or a face with its sources) played in real time, with controls, full screen and an overlay of fps, drops and latency; the engine is host/player's, the drawing shared with the studio (host/wx-canvas).
find_package(wxWidgets 3.2 REQUIRED COMPONENTS core base)
add_library(chartoon-player-ui STATIC src/scene_view.cpp src/stats_overlay.cpp src/player_frame.cpp)
target_include_directories(chartoon-player-ui PUBLIC src)
target_link_libraries(chartoon-player-ui PUBLIC chartoon-player chartoon-wx-canvas chartoon-websocket PkgConfig::CAIRO PRIVATE chartoon_warnings)
add_executable(chartoon-player-app src/player_main.cpp)
set_target_properties(chartoon-player-app PROPERTIES OUTPUT_NAME chartoon-player)
target_link_libraries(chartoon-player-app PRIVATE chartoon-player-ui CLI11::CLI11 chartoon_warnings)
install(TARGETS chartoon-player-app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
