// chartoon.polyline — provides the component type:
//   chartoon.polyline  an open line through points, with spline runs and invisible segments
#include "contour_component.hpp"

#include <chartoon/plugin.hpp>

static void registerPlugin(chartoon::Registry& r) { r.addComponentType(chartoon::components::polylineType()); }

CHARTOON_PLUGIN("chartoon.polyline", "0.1.0", registerPlugin)
