#include <chartoon/cairo_renderer.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face.hpp>
#include <chartoon/parameter.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/raster_image.hpp>
#include <chartoon/xml.hpp>

#include <cairo.h>

#include <cstring>

namespace chartoon {

CairoRenderer::CairoRenderer(cairo_t* cr) : cr_(cr) {
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
    cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_EVEN_ODD);
}

void CairoRenderer::save() {
    filled_ = nullptr;
    cairo_save(cr_);
}
void CairoRenderer::restore() {
    filled_ = nullptr;
    cairo_restore(cr_);
}

void CairoRenderer::transform(const Affine& m) {
    filled_ = nullptr;
    cairo_matrix_t cm{m.a, m.b, m.c, m.d, m.e, m.f};
    cairo_transform(cr_, &cm);
}

void CairoRenderer::addPath(const Path& path) {
    cairo_new_path(cr_);
    const auto& pts = path.points();
    std::size_t k = 0;
    for (Path::Op op : path.ops()) {
        switch (op) {
        case Path::Op::Move: cairo_move_to(cr_, pts[k].x, pts[k].y); ++k; break;
        case Path::Op::Line: cairo_line_to(cr_, pts[k].x, pts[k].y); ++k; break;
        case Path::Op::Cubic:
            cairo_curve_to(cr_, pts[k].x, pts[k].y, pts[k + 1].x, pts[k + 1].y, pts[k + 2].x, pts[k + 2].y);
            k += 3;
            break;
        case Path::Op::Close: cairo_close_path(cr_); break;
        }
    }
}

static void setColour(cairo_t* cr, Colour c, double opacity) {
    cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0 * opacity);
}

void CairoRenderer::fillPath(const Path& path, Colour colour, double opacity) {
    addPath(path);
    setColour(cr_, colour, opacity);
    cairo_fill_preserve(cr_);
    filled_ = &path;
}

void CairoRenderer::strokePath(const Path& path, Colour colour, double width, double opacity) {
    if (filled_ != &path) addPath(path);
    filled_ = nullptr;
    setColour(cr_, colour, opacity);
    cairo_set_line_width(cr_, width);
    cairo_stroke(cr_);
}

void CairoRenderer::drawImage(const RasterImage& image, const Affine& m, double opacity) {
    filled_ = nullptr;
    cairo_surface_t* s = cairo_image_surface_create_for_data(
        reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(image.pixels())), CAIRO_FORMAT_ARGB32,
        image.width(), image.height(), image.stride());
    cairo_save(cr_);
    transform(m);
    cairo_set_source_surface(cr_, s, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr_), CAIRO_FILTER_GOOD);
    cairo_new_path(cr_);
    cairo_rectangle(cr_, 0, 0, image.width(), image.height());
    cairo_clip(cr_);
    cairo_paint_with_alpha(cr_, opacity);
    cairo_restore(cr_);
    cairo_surface_destroy(s);
}

RasterCanvas::RasterCanvas(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range (1–16384)");
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
    if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(surface_);
        throw Error("cannot allocate a " + std::to_string(width) + "x" + std::to_string(height) + " image");
    }
}

RasterCanvas::~RasterCanvas() {
    if (surface_) cairo_surface_destroy(surface_);
}

RasterCanvas::RasterCanvas(RasterCanvas&& o) noexcept : surface_(o.surface_), width_(o.width_), height_(o.height_) {
    o.surface_ = nullptr;
}

RasterCanvas& RasterCanvas::operator=(RasterCanvas&& o) noexcept {
    std::swap(surface_, o.surface_);
    std::swap(width_, o.width_);
    std::swap(height_, o.height_);
    return *this;
}

RasterCanvas RasterCanvas::readPng(const std::filesystem::path& file) {
    cairo_surface_t* s = cairo_image_surface_create_from_png(file.c_str());
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
        std::string why = cairo_status_to_string(cairo_surface_status(s));
        cairo_surface_destroy(s);
        throw Error("cannot read PNG: " + why, file.string());
    }
    RasterCanvas c(cairo_image_surface_get_width(s), cairo_image_surface_get_height(s));
    cairo_t* cr = cairo_create(c.surface_);
    cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
    cairo_set_source_surface(cr, s, 0, 0);
    cairo_paint(cr);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    cairo_surface_flush(c.surface_);
    return c;
}

void RasterCanvas::writePng(const std::filesystem::path& file) const {
    cairo_surface_flush(surface_);
    std::string bytes;
    cairo_status_t st = cairo_surface_write_to_png_stream(
        surface_,
        [](void* closure, const unsigned char* data, unsigned int length) {
            static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
            return CAIRO_STATUS_SUCCESS;
        },
        &bytes);
    if (st != CAIRO_STATUS_SUCCESS) throw Error(std::string("cannot encode PNG: ") + cairo_status_to_string(st), file.string());
    writeFileAtomically(file, bytes);
}

int RasterCanvas::stride() const { return cairo_image_surface_get_stride(surface_); }
const unsigned char* RasterCanvas::data() const { return cairo_image_surface_get_data(surface_); }
unsigned char* RasterCanvas::data() { return cairo_image_surface_get_data(surface_); }
void RasterCanvas::markDirty() { cairo_surface_mark_dirty(surface_); }

void RasterCanvas::clear(std::optional<Colour> colour) {
    cairo_t* cr = cairo_create(surface_);
    cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
    if (colour) setColour(cr, *colour, 1.0);
    else cairo_set_source_rgba(cr, 0, 0, 0, 0);
    cairo_paint(cr);
    cairo_destroy(cr);
    cairo_surface_flush(surface_);
}

Colour RasterCanvas::pixel(int x, int y) const {
    cairo_surface_flush(surface_);
    std::uint32_t v;
    std::memcpy(&v, data() + static_cast<std::ptrdiff_t>(y) * stride() + x * 4, 4);
    unsigned a = v >> 24;
    auto un = [a](unsigned c) { return static_cast<std::uint8_t>(a ? (c * 255 + a / 2) / a : 0); };
    return Colour{un((v >> 16) & 255), un((v >> 8) & 255), un(v & 255), static_cast<std::uint8_t>(a)};
}

void RasterCanvas::copyFrom(const RasterCanvas& other) {
    if (other.width_ != width_ || other.height_ != height_) throw Error("canvas sizes differ");
    cairo_surface_flush(other.surface_);
    cairo_surface_flush(surface_);
    std::memcpy(data(), other.data(), static_cast<std::size_t>(stride()) * static_cast<std::size_t>(height_));
    cairo_surface_mark_dirty(surface_);
}

void renderPose(const Pose& pose, RasterCanvas& canvas, const Affine& view, std::optional<Colour> background,
                LayerSelection which) {
    canvas.clear(background);
    cairo_t* cr = cairo_create(canvas.surface());
    {
        CairoRenderer r(cr);
        r.transform(view);
        drawPose(r, pose, which);
    }
    cairo_destroy(cr);
    cairo_surface_flush(canvas.surface());
}

FramePainter::FramePainter(const Face& face, int width, int height, std::optional<Colour> background)
    : view_(fitTransform(face.width, face.height, width, height)), background_(width, height), static_(staticNodes(face)) {
    ParameterValues neutral(face.profile);
    background_.clear(background);
    cairo_t* cr = cairo_create(background_.surface());
    {
        CairoRenderer r(cr);
        r.transform(view_);
        drawPoseNodes(r, pose(face, neutral), static_, true);
    }
    cairo_destroy(cr);
    cairo_surface_flush(background_.surface());
}

void FramePainter::paint(const Pose& foreground, RasterCanvas& target) const {
    target.copyFrom(background_);
    cairo_t* cr = cairo_create(target.surface());
    {
        CairoRenderer r(cr);
        r.transform(view_);
        drawPoseNodes(r, foreground, static_, false);
    }
    cairo_destroy(cr);
    cairo_surface_flush(target.surface());
}

PixelRect FramePainter::paintChanges(const Pose& foreground, RasterCanvas& target) {
    if (target.width() != background_.width() || target.height() != background_.height())
        throw Error("a frame of " + std::to_string(background_.width()) + "x" + std::to_string(background_.height()) + " drawn into a canvas of " +
                    std::to_string(target.width()) + "x" + std::to_string(target.height()));
    if (target.data() != lastTarget_) damage_.reset();
    lastTarget_ = target.data();
    const PixelRect r = damage_.update(foreground, static_, view_, target.width(), target.height());
    if (r.empty()) return r;
    // The background comes back into the damage alone. Every component drawn then lies wholly
    // inside it (FrameDamage::growToWhole), so none needs a clip: each is drawn as a whole
    // redraw draws it (clipped, Cairo takes a slower path, and a cut shape's edges come out
    // a few levels off).
    cairo_t* cr = cairo_create(target.surface());
    cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
    cairo_set_source_surface(cr, background_.surface(), 0, 0);
    cairo_rectangle(cr, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
    cairo_fill(cr);
    cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
    {
        CairoRenderer cairo(cr);
        cairo.transform(view_);
        // What lies outside the damage is already on the canvas as it should be.
        for (std::size_t i = 0; i < foreground.components.size(); ++i)
            if (damage_.pixels(i).intersects(r)) drawComponent(cairo, foreground.components[i]);
    }
    cairo_destroy(cr);
    cairo_surface_flush(target.surface());
    return r;
}

} // namespace chartoon
