# chartoon-player: the wx-free Face Player engine — values from animations, movie scripts or live sources, frames on all cores, PNG/SVG sequences and video (MP4, WebM, GIF) through FFmpeg.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavfilter libswscale libswresample libavutil)
add_library(chartoon-player STATIC
  src/value_source.cpp
  src/frame_export.cpp
  src/image_sequence_sink.cpp
  src/video_sink.cpp
  src/audio_track.cpp
  src/live_mixer.cpp)
target_include_directories(chartoon-player PUBLIC include)
target_link_libraries(chartoon-player PUBLIC chartoon-sdk PRIVATE PkgConfig::FFMPEG PkgConfig::CAIRO Threads::Threads chartoon_warnings)
