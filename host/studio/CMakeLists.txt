# chartoon-studio: the wxWidgets host — the Face Editor and the Animation Editor's score over host/core (a library, so GUI tests drive the same windows).
find_package(wxWidgets 3.2 REQUIRED COMPONENTS aui propgrid core base)
add_library(chartoon-studio-ui STATIC
  src/studio_state.cpp
  src/face_canvas.cpp
  src/canvas_overlay.cpp
  src/parameters_panel.cpp
  src/properties_panel.cpp
  src/layers_panel.cpp
  src/palette_panel.cpp
  src/master_dialog.cpp
  src/autosave_path.cpp
  src/operator_dialog.cpp
  src/score_canvas.cpp
  src/score_panel.cpp
  src/main_frame.cpp)
target_include_directories(chartoon-studio-ui PUBLIC src)
# wx's settings travel with the target, so the GUI tests build against the same.
target_include_directories(chartoon-studio-ui SYSTEM PUBLIC ${wxWidgets_INCLUDE_DIRS})
target_compile_definitions(chartoon-studio-ui PUBLIC ${wxWidgets_DEFINITIONS})
target_compile_options(chartoon-studio-ui PUBLIC ${wxWidgets_CXX_FLAGS})
target_link_libraries(chartoon-studio-ui PUBLIC chartoon-core chartoon-score-view chartoon-player chartoon-speech chartoon-wx-canvas chartoon-sdk PkgConfig::CAIRO ${wxWidgets_LIBRARIES} PRIVATE chartoon_warnings)
add_executable(chartoon-studio src/studio_main.cpp)
target_link_libraries(chartoon-studio PRIVATE chartoon-studio-ui chartoon_warnings)
install(TARGETS chartoon-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
