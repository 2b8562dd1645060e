// The Cairo renderer, an image canvas to draw into and write PNGs from, and the frame
// painter a player uses to draw the static background once.
#pragma once

#include <chartoon/export.hpp>
#include <chartoon/frame_damage.hpp>
#include <chartoon/renderer.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

// Cairo stays out of the SDK's public dependencies: only the handle type is named.
typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace chartoon {

class Face;
struct Pose;

class CHARTOON_API CairoRenderer final : public Renderer {
public:
    explicit CairoRenderer(cairo_t* cr); // does not take ownership
    void save() override;
    void restore() override;
    void transform(const Affine& m) override;
    void fillPath(const Path& path, Colour colour, double opacity) override;
    void strokePath(const Path& path, Colour colour, double width, double opacity) override;
    void drawImage(const RasterImage& image, const Affine& imageToDrawing, double opacity) override;

private:
    void addPath(const Path& path);
    cairo_t* cr_;
    // The path just filled, still in Cairo: stroking the same path next (a shape whose outline
    // is its fill) strokes it as it is instead of building it again.
    const Path* filled_ = nullptr;
};

// A premultiplied ARGB32 image surface.
class CHARTOON_API RasterCanvas {
public:
    RasterCanvas(int width, int height);
    ~RasterCanvas();
    RasterCanvas(RasterCanvas&& o) noexcept;
    RasterCanvas& operator=(RasterCanvas&& o) noexcept;
    RasterCanvas(const RasterCanvas&) = delete;
    RasterCanvas& operator=(const RasterCanvas&) = delete;

    // Throws chartoon::Error when the file is missing or not a PNG.
    static RasterCanvas readPng(const std::filesystem::path& file);
    // Atomic: written beside the target, then renamed over it.
    void writePng(const std::filesystem::path& file) const;

    int width() const noexcept { return width_; }
    int height() const noexcept { return height_; }
    int stride() const;
    const unsigned char* data() const;
    unsigned char* data();
    // Call after writing to data() directly.
    void markDirty();
    cairo_surface_t* surface() const noexcept { return surface_; }
    // Clears to the colour (or to transparent).
    void clear(std::optional<Colour> colour);
    // Straight (not premultiplied) colour of a pixel.
    Colour pixel(int x, int y) const;
    void copyFrom(const RasterCanvas& other); // same size required

private:
    RasterCanvas() = default;
    cairo_surface_t* surface_ = nullptr;
    int width_ = 0, height_ = 0;
};

// Draws a whole pose onto a canvas under a view transform.
CHARTOON_API void renderPose(const Pose& pose, RasterCanvas& canvas, const Affine& view,
                             std::optional<Colour> background,
                             LayerSelection which = LayerSelection::All);

// For players: renders what never moves once — the background layers, and the foreground
// components below every animated one (staticNodes) — then paints each frame as that cached
// image plus the rest of the posed foreground.
class CHARTOON_API FramePainter {
public:
    FramePainter(const Face& face, int width, int height, std::optional<Colour> background);
    const Affine& view() const noexcept { return view_; }
    const RasterCanvas& background() const noexcept { return background_; }
    // `foreground` needs only the foreground layers (pose(face, values, false, true)).
    void paint(const Pose& foreground, RasterCanvas& target) const;
    // The same for a player drawing frame after frame into one canvas that nothing else draws
    // on: only the pixels where this frame differs from the one it painted last are copied
    // back from the background and drawn again. Returns them (empty: nothing changed).
    PixelRect paintChanges(const Pose& foreground, RasterCanvas& target);
    // The canvas paintChanges draws into lost its frame (drawn over): the next is drawn whole.
    void forget() { damage_.reset(); }

private:
    Affine view_;
    RasterCanvas background_;
    std::vector<char> static_;
    FrameDamage damage_;
    const unsigned char* lastTarget_ = nullptr;
};

} // namespace chartoon
