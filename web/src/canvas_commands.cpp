#include "canvas_commands.hpp"

#include <algorithm>

namespace chartoon::web {

void CanvasCommands::reset() {
    list_.clear();
    filled_ = nullptr;
}

void CanvasCommands::clear(Colour c, bool transparent) {
    op(Op::Clear);
    colour(c, transparent ? 0.0 : 1.0);
}

void CanvasCommands::save() {
    filled_ = nullptr;
    op(Op::Save);
}

void CanvasCommands::restore() {
    filled_ = nullptr;
    op(Op::Restore);
}

void CanvasCommands::transform(const Affine& m) {
    filled_ = nullptr;
    op(Op::Transform);
    list_.insert(list_.end(), {m.a, m.b, m.c, m.d, m.e, m.f});
}

void CanvasCommands::colour(Colour c, double opacity) {
    list_.insert(list_.end(), {double(c.r), double(c.g), double(c.b), c.a / 255.0 * opacity});
}

void CanvasCommands::path(const Path& p) {
    list_.push_back(static_cast<double>(p.ops().size()));
    const auto& pts = p.points();
    std::size_t k = 0;
    for (Path::Op o : p.ops()) {
        switch (o) {
        case Path::Op::Move:
            list_.insert(list_.end(), {double(PathOp::Move), pts[k].x, pts[k].y});
            ++k;
            break;
        case Path::Op::Line:
            list_.insert(list_.end(), {double(PathOp::Line), pts[k].x, pts[k].y});
            ++k;
            break;
        case Path::Op::Cubic:
            list_.insert(list_.end(), {double(PathOp::Cubic), pts[k].x, pts[k].y, pts[k + 1].x, pts[k + 1].y, pts[k + 2].x, pts[k + 2].y});
            k += 3;
            break;
        case Path::Op::Close: list_.push_back(double(PathOp::Close)); break;
        }
    }
}

void CanvasCommands::fillPath(const Path& p, Colour c, double opacity) {
    op(Op::Fill);
    colour(c, opacity);
    path(p);
    filled_ = &p;
}

void CanvasCommands::strokePath(const Path& p, Colour c, double width, double opacity) {
    // Canvas2D keeps the path it filled, as Cairo's fill_preserve does: an outline that is the
    // fill is stroked without being sent twice.
    op(filled_ == &p ? Op::StrokeFilled : Op::Stroke);
    colour(c, opacity);
    list_.push_back(width);
    if (filled_ != &p) path(p);
    filled_ = nullptr;
}

void CanvasCommands::drawImage(const RasterImage& image, const Affine& m, double opacity) {
    filled_ = nullptr;
    auto it = std::find(images_.begin(), images_.end(), &image);
    if (it == images_.end()) it = images_.insert(images_.end(), &image);
    op(Op::Image);
    list_.insert(list_.end(), {double(it - images_.begin()), m.a, m.b, m.c, m.d, m.e, m.f, opacity});
}

} // namespace chartoon::web
