// A plugin whose registration throws.
#include <chartoon/plugin.hpp>

#include <stdexcept>

static void registerPlugin(chartoon::Registry&) { throw std::runtime_error("boom while registering"); }
CHARTOON_PLUGIN("test.throwing", "1", registerPlugin)
