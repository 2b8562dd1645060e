#include <chartoon/core/face_state.hpp>

namespace chartoon::core {

FaceState captureState(const Face& f) {
    return {f.name, f.width, f.height, f.background, f.profile, f.components()};
}

void restoreState(Face& f, const FaceState& s) {
    f.name = s.name;
    f.width = s.width;
    f.height = s.height;
    f.background = s.background;
    f.profile = s.profile;
    f.mutableComponents() = s.components;
    f.bind();
}

} // namespace chartoon::core
