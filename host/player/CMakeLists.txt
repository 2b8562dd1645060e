# chartoon-player: the wx-free Face Player engine — values from animations, movie scripts, files and live sources (network inputs on their own threads), scenes of several faces, real-time playback with sound, and exporting frames through the registry's exporters (video_probe reads a video back for tests and benchmarks).
add_library(chartoon-player STATIC
  src/value_source.cpp
  src/frame_export.cpp
  src/video_probe.cpp
  src/sound_probe.cpp
  src/live_mixer.cpp
  src/endpoint.cpp
  src/live_binding.cpp
  src/live_input.cpp
  src/latency.cpp
  src/scene.cpp
  src/scene_player.cpp
  src/play_loop.cpp
  src/scene_export.cpp
  src/audio_player.cpp
  src/playback_clock.cpp
  src/sound_peaks.cpp
  src/play_request.cpp)
pkg_check_modules(PORTAUDIO REQUIRED IMPORTED_TARGET portaudio-2.0)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
target_include_directories(chartoon-player PUBLIC include)
target_link_libraries(chartoon-player PUBLIC chartoon-sdk chartoon-mapping PRIVATE PkgConfig::FFMPEG PkgConfig::CAIRO PkgConfig::PORTAUDIO PkgConfig::SNDFILE Threads::Threads chartoon_warnings)
