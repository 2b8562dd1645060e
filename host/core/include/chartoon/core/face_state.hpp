// A face's whole state as an immutable snapshot: components are shared, never edited in
// place once committed (edits clone first), so snapshots cost a list of pointers.
#pragma once

#include <chartoon/face.hpp>

#include <optional>
#include <string>
#include <vector>

namespace chartoon::core {

struct FaceState {
    std::string name;
    double width = 0, height = 0;
    std::optional<Colour> background;
    Profile profile;
    std::vector<ComponentPtr> components;
};

FaceState captureState(const Face& face);
// Puts the state back and binds the face.
void restoreState(Face& face, const FaceState& state);

} // namespace chartoon::core
