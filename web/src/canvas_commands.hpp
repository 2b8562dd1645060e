// The browser's Renderer: what a Pose draws, written as a flat list of numbers that the page
// replays on an HTML canvas's 2D context (web/js/canvas-replay.js). One list per frame, read by
// JavaScript straight out of the module's memory: one call across the boundary per frame, not
// one per path (docs/web.md, "Drawing in the page").
#pragma once

#include <chartoon/renderer.hpp>

#include <memory>
#include <vector>

namespace chartoon::web {

// The list's opcodes; each is followed by its operands. Colours are four numbers, red, green
// and blue in 0..255 and alpha in 0..1 (the colour's alpha times the opacity). A path is
// its number of commands, then each command's code and points: Move x y, Line x y,
// Cubic x1 y1 x2 y2 x y, Close.
enum class Op : int {
    Clear = 1,         // r g b a: the whole canvas, in device pixels (a = 0: transparent)
    Save = 2,          //
    Restore = 3,       //
    Transform = 4,     // a b c d e f: post-multiplied, as Canvas2D's transform()
    Fill = 5,          // r g b a path: even-odd
    Stroke = 6,        // r g b a width path: round joins and caps
    StrokeFilled = 7,  // r g b a width: the path just filled
    Image = 8,         // index a b c d e f opacity: image `index` of images(), mapped by the affine
};
enum class PathOp : int { Move = 0, Line = 1, Cubic = 2, Close = 3 };

class CanvasCommands final : public Renderer {
public:
    void clear(Colour c, bool transparent);
    void save() override;
    void restore() override;
    void transform(const Affine& m) override;
    void fillPath(const Path& path, Colour colour, double opacity) override;
    void strokePath(const Path& path, Colour colour, double width, double opacity) override;
    void drawImage(const RasterImage& image, const Affine& imageToDrawing, double opacity) override;

    // A new frame: the list emptied, its memory kept.
    void reset();
    const std::vector<double>& list() const noexcept { return list_; }
    // Every image drawn so far, in the order of their indices; the page turns each into a
    // bitmap once.
    const std::vector<const RasterImage*>& images() const noexcept { return images_; }

private:
    void op(Op o) { list_.push_back(static_cast<double>(o)); }
    void colour(Colour c, double opacity);
    void path(const Path& p);
    std::vector<double> list_;
    std::vector<const RasterImage*> images_;
    const Path* filled_ = nullptr;
};

} // namespace chartoon::web
