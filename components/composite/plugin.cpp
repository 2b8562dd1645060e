// chartoon.composite — provides the component type:
//   chartoon.composite  components grouped to move, scale and flip as one
#include "composite_component.hpp"

#include <chartoon/plugin.hpp>

static void registerPlugin(chartoon::Registry& r) { r.addComponentType(chartoon::components::compositeType()); }

CHARTOON_PLUGIN("chartoon.composite", "0.1.0", registerPlugin)
