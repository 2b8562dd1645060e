# chartoon-speech: lip-sync from the sound alone — speech read at 16 kHz, its phonemes recognised with PocketSphinx (optionally aligned to a transcript), and loudness where nothing is recognised (docs/lipsync.md).
pkg_check_modules(POCKETSPHINX REQUIRED pocketsphinx sphinxbase)
# Debian's pocketsphinx.pc names /usr/include/sphinxbase, which its packages do not make (the
# headers are under the multiarch folder): only the folders that are there.
set(CHARTOON_POCKETSPHINX_INCLUDES "")
foreach(dir IN LISTS POCKETSPHINX_INCLUDE_DIRS)
  if(EXISTS "${dir}")
    list(APPEND CHARTOON_POCKETSPHINX_INCLUDES "${dir}")
  endif()
endforeach()
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
add_library(chartoon-speech STATIC
  src/speech_audio.cpp
  src/phoneme_recogniser.cpp
  src/sound_lipsync.cpp)
target_include_directories(chartoon-speech PUBLIC include)
target_include_directories(chartoon-speech SYSTEM PRIVATE ${CHARTOON_POCKETSPHINX_INCLUDES})
target_link_libraries(chartoon-speech PUBLIC chartoon-sdk PRIVATE ${POCKETSPHINX_LINK_LIBRARIES} PkgConfig::SAMPLERATE PkgConfig::SNDFILE chartoon_warnings)
# Debian's acoustic model and dictionary (pocketsphinx-en-us).
target_compile_definitions(chartoon-speech PRIVATE CHARTOON_POCKETSPHINX_MODEL="/usr/share/pocketsphinx/model/en-us")
