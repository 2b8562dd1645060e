// Mirroring a component (flipping it left-right or upside down) without turning parameters
// that mean a screen direction round: after a flip, "Look right" still looks right, while
// a parameter that means an anatomical direction ("brow inner end up", "mouth corner out")
// is mirrored with the shape (docs/architecture.md, "Model: parameters").
#pragma once

#include <chartoon/component.hpp>
#include <chartoon/export.hpp>

#include <functional>
#include <string>

namespace chartoon {

// Call after c.transformRest(m): where m mirrors an axis (a negative scale on it), every
// drive of c and of the components inside it whose parameter `isScreen` is reflected about
// its rest value on that axis, so it moves the way it did on screen before the flip.
// Translations driven by such parameters are turned back likewise.
CHARTOON_API void keepScreenDirections(Component& c, const Affine& m,
                                       const std::function<bool(const std::string& parameter)>& isScreen);

} // namespace chartoon
