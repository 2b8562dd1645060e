// chartoon.point-skeleton — provides the component type:
//   chartoon.point-skeleton  a body whose points keep their offset from the nearest skeleton point
#include "skeleton_component.hpp"

#include <chartoon/plugin.hpp>

static void registerPlugin(chartoon::Registry& r) { r.addComponentType(chartoon::components::pointSkeletonType()); }

CHARTOON_PLUGIN("chartoon.point-skeleton", "0.1.0", registerPlugin)
