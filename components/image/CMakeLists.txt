# The image component plugin (chartoon.image): a PNG, JPEG or GIF picture in a rectangle given by its points.
chartoon_add_plugin(chartoon-image image_component.cpp plugin.cpp)
