# The contour component shared by the polyline and polygon plugins (a static library each links in).
add_library(chartoon-contour STATIC contour_component.cpp)
target_include_directories(chartoon-contour PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chartoon-contour PUBLIC chartoon-sdk PRIVATE chartoon_warnings)
