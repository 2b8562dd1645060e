// chartoon.image — provides the component type:
//   chartoon.image  a PNG, JPEG or GIF picture in the rectangle of its points
#include "image_component.hpp"

#include <chartoon/plugin.hpp>

static void registerPlugin(chartoon::Registry& r) { r.addComponentType(chartoon::components::imageType()); }

CHARTOON_PLUGIN("chartoon.image", "0.1.0", registerPlugin)
