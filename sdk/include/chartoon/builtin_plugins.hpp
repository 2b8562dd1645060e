// Plugins linked into the program instead of loaded from files: the browser build, which
// cannot load code at run time, links the first-party component types in this way
// (docs/web.md, "One engine, compiled twice").
#pragma once

#include <chartoon/export.hpp>

#include <cstddef>

namespace chartoon {

class Registry;

// Registers every plugin built with CHARTOON_STATIC_PLUGINS and linked into this program,
// with loadPlugin()'s checks: each is recorded as loaded (its file is "built in") or rejected
// with its reason. Returns how many were loaded.
CHARTOON_API std::size_t loadBuiltinPlugins(Registry& registry);

} // namespace chartoon
