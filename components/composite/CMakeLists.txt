# The composite component plugin (chartoon.composite): components grouped into one that moves, scales and flips as a unit.
chartoon_add_plugin(chartoon-composite composite_component.cpp plugin.cpp)
