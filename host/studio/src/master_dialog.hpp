// Choosing the parameter a new master point moves by: an existing one, or a new one typed
// in, and the axis; the point's range starts a little either side of its rest, so that both
// of its crosses can be grabbed at once.
#pragma once

#include <chartoon/core/commands.hpp>
#include <chartoon/face.hpp>

#include <optional>
#include <string>

class wxWindow;

namespace chartoon::studio {

// What a choice of parameter id and axis means for point `p` of `componentId`: a new
// parameter (-1…1) when the face has none of that id; the ends `reach` units either side of
// the rest, on the sides the parameter moves to (none below a neutral that is its min).
core::MasterSetup masterSetupFor(const Face& face, const std::string& componentId, const ControlPoint& p,
                                 const std::string& parameter, char axis, double reach = 10);

// Asks with a dialog; nullopt when cancelled.
std::optional<core::MasterSetup> askMasterSetup(wxWindow* parent, const Face& face, const std::string& componentId,
                                                const ControlPoint& p, char axis);

} // namespace chartoon::studio
