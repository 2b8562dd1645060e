// What a player has to draw again between two frames: the pixels of every component whose
// drawing changed, where it was and where it is now. A player drawing into the canvas that
// holds its last frame repaints only those (docs/architecture.md, "Drawing only what changed").
#pragma once

#include <chartoon/export.hpp>
#include <chartoon/geometry.hpp>

#include <cstdint>
#include <vector>

namespace chartoon {

struct Pose;
struct PosedComponent;

// Whole device pixels [x0, x1) × [y0, y1).
struct CHARTOON_API PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

    bool empty() const { return x1 <= x0 || y1 <= y0; }
    long area() const { return empty() ? 0 : static_cast<long>(x1 - x0) * (y1 - y0); }
    void include(const PixelRect& o);
    bool intersects(const PixelRect& o) const;
    PixelRect clippedTo(int width, int height) const;
    friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

// Every pixel the component can touch when drawn under `view` (drawing → device): its paths'
// control points (a cubic stays inside them), half its stroke (joins and caps are round), its
// images' corners, and a pixel more each side for antialiasing. Empty when it draws nothing.
CHARTOON_API PixelRect devicePixels(const PosedComponent& pc, const Affine& view);

// A fingerprint of everything the component draws: equal fingerprints, equal pixels.
CHARTOON_API std::uint64_t drawingFingerprint(const PosedComponent& pc);

// Follows one face's frames on one canvas.
class CHARTOON_API FrameDamage {
public:
    // Measures this frame — the components of `pose` whose node is not marked in `skip` (what
    // the cached background already holds), drawn under `view` onto width × height — and
    // returns the pixels that differ from the last frame measured, grown to whole components
    // (growToWhole) and cut to the canvas. The first frame, one after reset(), and one under
    // another view or size, is the whole canvas.
    PixelRect update(const Pose& pose, const std::vector<char>& skip, const Affine& view, int width, int height);
    // Grows `pixels` until every component of the last measured pose that reaches into them
    // lies wholly inside; true when it grew. A shape redrawn cut by the edge of a clip has
    // edges up to three levels apart from the shape drawn whole (seen on the default face's
    // cheeks), so what is drawn again is drawn whole, and needs no clip; then the frames are
    // the same.
    bool growToWhole(PixelRect& pixels) const;
    // The canvas no longer holds the last frame (drawn over, replaced): all of the next is new.
    void reset();
    // The pixels component `i` of the last measured pose covers (empty for skipped ones).
    const PixelRect& pixels(std::size_t i) const { return i < last_.size() ? last_[i].pixels : none_; }

private:
    struct Entry {
        int node = -1;
        std::uint64_t print = 0;
        PixelRect pixels;
    };
    std::vector<Entry> last_, next_;
    Affine view_;
    int width_ = -1, height_ = -1;
    PixelRect none_;
};

} // namespace chartoon
