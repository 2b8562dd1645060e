#include <chartoon/frame_damage.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/raster_image.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace chartoon {

void PixelRect::include(const PixelRect& o) {
    if (o.empty()) return;
    if (empty()) {
        *this = o;
        return;
    }
    x0 = std::min(x0, o.x0);
    y0 = std::min(y0, o.y0);
    x1 = std::max(x1, o.x1);
    y1 = std::max(y1, o.y1);
}

bool PixelRect::intersects(const PixelRect& o) const {
    return !empty() && !o.empty() && x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
}

PixelRect PixelRect::clippedTo(int width, int height) const {
    PixelRect r{std::max(x0, 0), std::max(y0, 0), std::min(x1, width), std::min(y1, height)};
    return r.empty() ? PixelRect{} : r;
}

namespace {

// Drawing-space bounds of a drawable's ink, before the stroke's width.
void includePoints(Bounds& b, const std::vector<Point>& pts) {
    for (Point p : pts) b.include(p);
}

// A word-at-a-time mix (FNV-1a's constants over 64-bit words rather than bytes): fast on
// the few hundred numbers a component draws, and any change of any of them changes it.
struct Mix {
    std::uint64_t h = 0xcbf29ce484222325ull;
    void word(std::uint64_t w) { h = (h ^ w) * 0x100000001b3ull; }
    void number(double d) {
        if (d == 0) d = 0; // -0 draws as 0
        std::uint64_t bits; // memcpy, not std::bit_cast: the browser build's libc++ 13 lacks it
        std::memcpy(&bits, &d, sizeof bits);
        word(bits);
    }
    void colour(Colour c) { word((std::uint64_t{c.r} << 24) | (std::uint64_t{c.g} << 16) | (std::uint64_t{c.b} << 8) | c.a); }
    void path(const Path& p) {
        word(p.ops().size());
        std::uint64_t ops = 0;
        int n = 0;
        for (Path::Op op : p.ops()) {
            ops = (ops << 2) | static_cast<std::uint64_t>(op);
            if (++n == 32) word(ops), ops = 0, n = 0;
        }
        word(ops);
        for (Point q : p.points()) number(q.x), number(q.y);
    }
    void affine(const Affine& m) {
        number(m.a), number(m.b), number(m.c), number(m.d), number(m.e), number(m.f);
    }
};

} // namespace

PixelRect devicePixels(const PosedComponent& pc, const Affine& view) {
    if (!pc.visible) return {};
    Bounds device;
    auto add = [&](const Bounds& b, double inflate) {
        if (b.empty()) return;
        const Bounds g = b.inflated(inflate);
        for (Point p : {Point{g.minX, g.minY}, Point{g.maxX, g.minY}, Point{g.minX, g.maxY}, Point{g.maxX, g.maxY}}) device.include(view.apply(p));
    };
    for (const auto& d : pc.drawables) {
        const Style& s = d.style;
        if (d.kind == Drawable::Kind::Image && d.image) {
            Bounds b;
            const double w = d.image->width(), h = d.image->height();
            for (Point p : {Point{0, 0}, Point{w, 0}, Point{0, h}, Point{w, h}}) b.include(d.imageToDrawing.apply(p));
            add(b, 0);
        }
        if (d.kind == Drawable::Kind::Shape && s.filled && !s.fill.transparent()) {
            Bounds b;
            includePoints(b, d.fill.points());
            add(b, 0);
        }
        if (s.stroked()) {
            Bounds b;
            includePoints(b, d.outline().points());
            add(b, s.strokeWidth / 2);
        }
    }
    if (device.empty() || !std::isfinite(device.minX) || !std::isfinite(device.minY) || !std::isfinite(device.maxX) || !std::isfinite(device.maxY))
        return {};
    // Antialiasing reaches into the pixel a coordinate falls in; one more each side is margin.
    auto lo = [](double v) { return static_cast<int>(std::clamp(std::floor(v) - 1, -1e9, 1e9)); };
    auto hi = [](double v) { return static_cast<int>(std::clamp(std::ceil(v) + 1, -1e9, 1e9)); };
    return {lo(device.minX), lo(device.minY), hi(device.maxX), hi(device.maxY)};
}

std::uint64_t drawingFingerprint(const PosedComponent& pc) {
    Mix m;
    m.word(pc.visible ? 1 : 2);
    if (!pc.visible) return m.h;
    m.word(pc.drawables.size());
    for (const auto& d : pc.drawables) {
        const Style& s = d.style;
        m.word(static_cast<std::uint64_t>(d.kind) | (s.filled ? 4u : 0u) | (d.strokeIsFill ? 8u : 0u));
        m.colour(s.fill);
        m.colour(s.stroke);
        m.number(s.strokeWidth);
        m.number(s.opacity);
        m.path(d.fill);
        if (!d.strokeIsFill) m.path(d.stroke);
        if (d.kind == Drawable::Kind::Image) {
            m.word(reinterpret_cast<std::uintptr_t>(d.image.get()));
            m.affine(d.imageToDrawing);
        }
    }
    return m.h;
}

bool FrameDamage::growToWhole(PixelRect& pixels) const {
    bool grew = false;
    for (bool again = true; again;) {
        again = false;
        for (const Entry& e : last_) {
            if (!e.pixels.intersects(pixels)) continue;
            PixelRect with = pixels;
            with.include(e.pixels);
            if (with == pixels) continue;
            pixels = with;
            again = grew = true;
        }
    }
    return grew;
}

void FrameDamage::reset() {
    last_.clear();
    width_ = height_ = -1;
}

PixelRect FrameDamage::update(const Pose& pose, const std::vector<char>& skip, const Affine& view, int width, int height) {
    const bool fresh = width != width_ || height != height_ || !(view == view_) || last_.size() != pose.components.size();
    next_.resize(pose.components.size());
    PixelRect damage;
    for (std::size_t i = 0; i < pose.components.size(); ++i) {
        const PosedComponent& pc = pose.components[i];
        Entry& e = next_[i];
        e.node = pc.node;
        const bool skipped = pc.node >= 0 && static_cast<std::size_t>(pc.node) < skip.size() && skip[static_cast<std::size_t>(pc.node)];
        if (skipped) {
            e.print = 0;
            e.pixels = {};
            continue;
        }
        e.print = drawingFingerprint(pc);
        e.pixels = devicePixels(pc, view);
        if (fresh) continue;
        const Entry& before = last_[i];
        // Changed, or another component in its place: where it was and where it is.
        if (before.node != e.node || before.print != e.print) {
            damage.include(before.pixels);
            damage.include(e.pixels);
        }
    }
    std::swap(last_, next_);
    view_ = view;
    width_ = width;
    height_ = height;
    if (fresh) return PixelRect{0, 0, width, height}.clippedTo(width, height);
    // Cut to the canvas only once grown: a shape the canvas's own edge cuts is cut the same
    // way drawn whole.
    growToWhole(damage);
    return damage.clippedTo(width, height);
}

} // namespace chartoon
