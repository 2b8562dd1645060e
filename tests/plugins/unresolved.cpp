// A real shared library the dynamic loader refuses: it needs a symbol nothing provides. Its
// reason must be the loader's ("undefined symbol: …"), not an error code.
#include <chartoon/plugin.hpp>

extern "C" void chartoon_test_symbol_nobody_defines();

namespace {
void registerPlugin(chartoon::Registry&) { chartoon_test_symbol_nobody_defines(); }
} // namespace
CHARTOON_PLUGIN("test.unresolved", "1.0", registerPlugin)
