# libchartoon-sdk: the model and the extension points — geometry, parameters, points, components and their registry, faces and their files, posing, the renderers, the plugin loader (in the browser build, a static library without Cairo, SVG or plugin loading).
# What both builds compile; the native build adds Cairo, SVG, image decoding and plugin loading,
# the browser build (docs/web.md) its own image hand-over.
set(CHARTOON_SDK_PORTABLE_SOURCES
  src/error.cpp
  src/xml.cpp
  src/input_file.cpp
  src/output_file.cpp
  src/geometry.cpp
  src/path.cpp
  src/style.cpp
  src/parameter.cpp
  src/layer_and_points.cpp
  src/component.cpp
  src/mirroring.cpp
  src/component_io.cpp
  src/registry.cpp
  src/face.cpp
  src/face_io.cpp
  src/pose.cpp
  src/contour.cpp
  src/renderer.cpp
  src/frame_damage.cpp
  src/part.cpp
  src/animation.cpp
  src/animation_file.cpp
  src/expression.cpp
  src/phoneme_shapes.cpp
  src/movie_script.cpp
  src/operator.cpp
  src/importer.cpp
  src/exporter.cpp
  src/live_source.cpp
  src/raster_image_pixels.cpp
  src/plugin_registration.cpp
  src/builtin_plugins.cpp
)
if(EMSCRIPTEN)
  add_library(chartoon-sdk STATIC ${CHARTOON_SDK_PORTABLE_SOURCES} src/raster_image_browser.cpp)
  target_include_directories(chartoon-sdk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_definitions(chartoon-sdk PRIVATE CHARTOON_SDK_BUILDING)
  target_link_libraries(chartoon-sdk PUBLIC chartoon_boost_headers PRIVATE chartoon_warnings)
  return()
endif()

add_library(chartoon-sdk SHARED ${CHARTOON_SDK_PORTABLE_SOURCES}
  src/raster_image.cpp
  src/cairo_renderer.cpp
  src/svg_renderer.cpp
  src/plugin_loader.cpp
  src/elf_exports.cpp
)
add_library(CharToon::sdk ALIAS chartoon-sdk)
target_include_directories(chartoon-sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(chartoon-sdk PRIVATE CHARTOON_SDK_BUILDING BOOST_DLL_USE_STD_FS)
target_compile_features(chartoon-sdk PUBLIC cxx_std_20)
# Boost headers are public (plugin.hpp uses Boost.DLL's alias); Cairo and gdk-pixbuf are not.
target_link_libraries(chartoon-sdk
  PUBLIC Boost::headers
  PRIVATE PkgConfig::CAIRO PkgConfig::GDKPIXBUF ${CMAKE_DL_LIBS} chartoon_warnings)
set_target_properties(chartoon-sdk PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  OUTPUT_NAME chartoon-sdk
  EXPORT_NAME sdk)

install(TARGETS chartoon-sdk EXPORT CharToonTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/chartoon DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
