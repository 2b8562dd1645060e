// chartoon.polygon — provides the component type:
//   chartoon.polygon  a closed outline, filled or empty, with spline runs and invisible segments
#include "contour_component.hpp"

#include <chartoon/plugin.hpp>

static void registerPlugin(chartoon::Registry& r) { r.addComponentType(chartoon::components::polygonType()); }

CHARTOON_PLUGIN("chartoon.polygon", "0.1.0", registerPlugin)
