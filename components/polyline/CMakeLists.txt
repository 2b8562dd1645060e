# The polyline component plugin (chartoon.polyline): an open line through points.
chartoon_add_plugin(chartoon-polyline plugin.cpp)
target_link_libraries(chartoon-polyline PRIVATE chartoon-contour)
