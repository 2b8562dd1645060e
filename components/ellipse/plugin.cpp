// chartoon.ellipse — provides the component type:
//   chartoon.ellipse  an ellipse from its centre and two radius points
#include "ellipse_component.hpp"

#include <chartoon/plugin.hpp>

static void registerPlugin(chartoon::Registry& r) { r.addComponentType(chartoon::components::ellipseType()); }

CHARTOON_PLUGIN("chartoon.ellipse", "0.1.0", registerPlugin)
