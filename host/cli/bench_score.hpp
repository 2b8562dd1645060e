// The Animation Editor's figures for `chartoon bench`: redrawing the score of dense tracked
// data, and what one step of dragging the cursor costs until the face is drawn posed.
#pragma once

#include <chartoon/face.hpp>

#include <ostream>

namespace chartoon::cli {

// `face` has parameters p0…p(n−1) (the bench's synthetic face): the score gets a channel for
// each, a knot per frame at 30 fps for ten minutes.
void benchScore(const Face& face, std::ostream& out);

} // namespace chartoon::cli
