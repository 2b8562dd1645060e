# The point-skeleton component plugin (chartoon.point-skeleton): a body moved by the nearest point of a skeleton.
chartoon_add_plugin(chartoon-point-skeleton plugin.cpp)
target_link_libraries(chartoon-point-skeleton PRIVATE chartoon-skeleton)
