# The polygon component plugin (chartoon.polygon): a closed outline, filled or empty.
chartoon_add_plugin(chartoon-polygon plugin.cpp)
target_link_libraries(chartoon-polygon PRIVATE chartoon-contour)
