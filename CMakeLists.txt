# CharToon: design and animate 2D cartoon faces — the SDK, its first-party plugins, the programs and the tests.
cmake_minimum_required(VERSION 3.25)
project(CharToon VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Plugins and the SDK export only what they mean to.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

include(GNUInstallDirs)

# The build tree mirrors the installed layout (bin/, lib/, lib/chartoon/plugins/) so the
# SDK finds its plugins beside itself in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CHARTOON_PLUGIN_SUBDIR chartoon/plugins)
set(CHARTOON_BUILD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${CHARTOON_PLUGIN_SUBDIR})
# Programs and plugins find the SDK relative to themselves ($ORIGIN), the same in the build
# tree as installed, so the build's RUNPATH is the installed one: CMake's build RPATH would
# hold the build folder padded with ':' for rewriting at install, and an empty entry is read
# by the loader as the working directory (a library left there would be loaded).
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)

# Warnings for project code only; -Werror is left to developers who ask for it. Schemas
# (operator arguments, properties) are aggregates whose trailing fields are left to their
# defaults on purpose, so missing initialisers are not warned about.
add_library(chartoon_warnings INTERFACE)
target_compile_options(chartoon_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wno-missing-field-initializers)
option(CHARTOON_WERROR "Treat warnings as errors" OFF)
if(CHARTOON_WERROR)
  target_compile_options(chartoon_warnings INTERFACE -Werror)
endif()

if(EMSCRIPTEN)
  include(cmake/Web.cmake)
  return()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(GDKPIXBUF REQUIRED IMPORTED_TARGET gdk-pixbuf-2.0)
# Video: the video exporters and the player's video probe.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libavfilter libswscale libswresample libavutil)
# Live sources: OSC for the VMC protocol.
pkg_check_modules(LIBLO REQUIRED IMPORTED_TARGET liblo)
# LLV's recordings of live packets are gzip files.
find_package(ZLIB REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

include(cmake/CharToonPlugin.cmake)

add_subdirectory(sdk)
add_subdirectory(components)
add_subdirectory(plugins)
add_subdirectory(host)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

include(cmake/Install.cmake)
