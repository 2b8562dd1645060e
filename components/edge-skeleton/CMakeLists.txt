# The edge-skeleton component plugin (chartoon.edge-skeleton): a body moved by the nearest edge of a skeleton.
chartoon_add_plugin(chartoon-edge-skeleton plugin.cpp)
target_link_libraries(chartoon-edge-skeleton PRIVATE chartoon-skeleton)
