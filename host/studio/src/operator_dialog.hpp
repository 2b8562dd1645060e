// A dialog made from an operator's argument schema — a field per argument, of the argument's
// kind, with its default and description — so that no operator needs GUI code of its own.
#pragma once

#include <chartoon/operator.hpp>

#include <wx/window.h>

#include <map>
#include <optional>
#include <string>

namespace chartoon::studio {

// The arguments the user gave (checked against the schema), or nullopt when cancelled. An
// operator without arguments runs at once.
std::optional<std::map<std::string, std::string>> askOperatorArguments(wxWindow* parent, const OperatorType& op);

} // namespace chartoon::studio
