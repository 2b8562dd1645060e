# The ellipse component plugin (chartoon.ellipse): an ellipse given by its centre and two radius points.
chartoon_add_plugin(chartoon-ellipse ellipse_component.cpp plugin.cpp)
