# The skeleton component shared by the point- and edge-skeleton plugins (a static library each links in).
add_library(chartoon-skeleton STATIC skeleton_component.cpp skeleton_binding.cpp)
target_include_directories(chartoon-skeleton PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chartoon-skeleton PUBLIC chartoon-sdk PRIVATE chartoon_warnings)
