# An example third-party component plugin (a heart), built against an installed CharToon SDK.
cmake_minimum_required(VERSION 3.25)
project(ExampleHeartPlugin VERSION 1.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(CharToon 0.1 REQUIRED)

add_library(example-heart MODULE heart.cpp)
target_link_libraries(example-heart PRIVATE CharToon::sdk)
set_target_properties(example-heart PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
