// chartoon.edge-skeleton — provides the component type:
//   chartoon.edge-skeleton  a body whose points keep their place relative to the nearest skeleton edge
#include "skeleton_component.hpp"

#include <chartoon/plugin.hpp>

static void registerPlugin(chartoon::Registry& r) { r.addComponentType(chartoon::components::edgeSkeletonType()); }

CHARTOON_PLUGIN("chartoon.edge-skeleton", "0.1.0", registerPlugin)
