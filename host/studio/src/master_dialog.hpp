// Choosing the parameter a new master point moves by: an existing one, or a new one typed
// in, and the axis; the point's range starts a little either side of its rest, so that both
// of its crosses can be grabbed at once.
#pragma once

#include <chartoon/core/commands.hpp>
#include <chartoon/face.hpp>

#include <wx/gdicmn.h>

#include <functional>
#include <optional>
#include <string>

class wxWindow;

namespace chartoon::studio {

// What a choice of parameter id and axis means for point `p` of `componentId`: a new
// parameter (-1…1, in the group of the parameters named like it, else the component's) when
// the face has none of that id; the ends `reach` units either side of the rest, on the sides
// the parameter moves to (none below a neutral that is its min). At the parameter's max the
// point goes up (y) or right (x) — a smile's corners rise as it grows — unless `reversed`.
core::MasterSetup masterSetupFor(const Face& face, const std::string& componentId, const ControlPoint& p,
                                 const std::string& parameter, char axis, double reach = 10, bool reversed = false);

// Asks with a dialog: the parameter, the axis, which way its max goes and how far. Each
// change is shown at once through `preview` (the canvas draws the point's range there);
// nullopt when cancelled.
std::optional<core::MasterSetup> askMasterSetup(wxWindow* parent, const Face& face, const std::string& componentId,
                                                const ControlPoint& p, char axis,
                                                const std::function<void(const core::MasterSetup&)>& preview = {},
                                                std::optional<wxRect> keepClear = std::nullopt);

} // namespace chartoon::studio
