// Calls into code a plugin provides, guarded: whatever such a call throws reaches the host as
// a chartoon::Error naming the component type and its plugin, never as a foreign exception
// escaping through an event handler (docs/architecture.md, "Contracts between host and plugins").
#pragma once

#include <chartoon/component.hpp>
#include <chartoon/error.hpp>
#include <chartoon/export.hpp>

#include <new>
#include <string_view>
#include <utility>

namespace chartoon {

// Called inside a catch block: rethrows the exception being handled as a chartoon::Error
// saying that c's type (and its plugin) failed while `what` ("posing") component c. A
// chartoon::Error is kept as it is (it is the type's own message); std::bad_alloc stays itself.
[[noreturn]] CHARTOON_API void rethrowFromComponentType(const Component& c, std::string_view what);

// Runs f(), which calls into c's type, turning what it throws into a chartoon::Error. Costs
// nothing unless something is thrown.
template <class F>
decltype(auto) guarded(const Component& c, std::string_view what, F&& f) {
    try {
        return std::forward<F>(f)();
    } catch (...) {
        rethrowFromComponentType(c, what);
    }
}

} // namespace chartoon
