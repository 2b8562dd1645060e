# The browser build (docs/web.md): the SDK and the first-party component types compiled to
# WebAssembly with Debian's emscripten, the components linked in rather than loaded, and the
# web player around them. Nothing of the native build's libraries is looked for.

# Boost is header-only here (PropertyTree). The toolchain searches only emscripten's sysroot,
# and adding /usr/include would put the host's C library before emscripten's: a folder holding
# nothing but a link to Boost's headers gives the compiler Boost alone.
set(CHARTOON_BOOST_INCLUDE ${CMAKE_BINARY_DIR}/boost-include)
if(NOT EXISTS ${CHARTOON_BOOST_INCLUDE}/boost/version.hpp)
  if(NOT EXISTS /usr/include/boost/version.hpp)
    message(FATAL_ERROR "the browser build needs Boost's headers in /usr/include/boost (libboost-dev)")
  endif()
  file(MAKE_DIRECTORY ${CHARTOON_BOOST_INCLUDE})
  file(CREATE_LINK /usr/include/boost ${CHARTOON_BOOST_INCLUDE}/boost SYMBOLIC)
endif()
add_library(chartoon_boost_headers INTERFACE)
target_include_directories(chartoon_boost_headers SYSTEM INTERFACE ${CHARTOON_BOOST_INCLUDE})

# C++ exceptions carry every file error (file:line: message); emscripten leaves them out
# unless asked, at compile and at link time alike.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)
# Plugins hand their manifests to the SDK as the program starts (chartoon/plugin.hpp).
add_compile_definitions(CHARTOON_STATIC_PLUGINS)

# chartoon_add_plugin(NAME SOURCES...): in this build a plugin is an object library whose
# objects the web player links in whole, so that no static registration is dropped.
function(chartoon_add_plugin name)
  add_library(${name} OBJECT ${ARGN})
  target_link_libraries(${name} PRIVATE chartoon-sdk chartoon_warnings)
  set_property(GLOBAL APPEND PROPERTY CHARTOON_BUILTIN_PLUGINS ${name})
endfunction()

add_subdirectory(sdk)
add_subdirectory(components)
# The ascii live protocol, for the page's live mode over a WebSocket.
add_subdirectory(plugins/live-ascii)
add_subdirectory(web)
