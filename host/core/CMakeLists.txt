# chartoon-core: the wx-free editing logic — face and animation documents, undoable commands and operators, the score's commands, expressions applied to faces, lip-sync, selection, Test Mode, parts and the part library.
add_library(chartoon-core STATIC
  src/face_state.cpp
  src/history.cpp
  src/document.cpp
  src/commit.cpp
  src/change_set.cpp
  src/component_commands.cpp
  src/point_commands.cpp
  src/parameter_commands.cpp
  src/part_commands.cpp
  src/part_library.cpp
  src/selection.cpp
  src/test_mode.cpp
  src/animation_document.cpp
  src/knot_commands.cpp
  src/slice_commands.cpp
  src/label_commands.cpp
  src/express.cpp
  src/lipsync.cpp
  src/viseme_map.cpp)
target_include_directories(chartoon-core PUBLIC include)
target_link_libraries(chartoon-core PUBLIC chartoon-sdk chartoon-mapping PRIVATE chartoon_warnings)
target_compile_definitions(chartoon-core PRIVATE CHARTOON_SOURCE_REPERTOIRE="${PROJECT_SOURCE_DIR}/repertoire")
