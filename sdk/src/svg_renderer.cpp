#include <chartoon/pose.hpp>
#include <chartoon/raster_image.hpp>
#include <chartoon/svg_renderer.hpp>
#include <chartoon/xml.hpp>

namespace chartoon {
namespace {

std::string base64(const std::string& in) {
    static constexpr char table[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((in.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                     static_cast<unsigned char>(in[i + 2]);
        out += table[(v >> 18) & 63]; out += table[(v >> 12) & 63]; out += table[(v >> 6) & 63]; out += table[v & 63];
    }
    if (i < in.size()) {
        unsigned v = static_cast<unsigned char>(in[i]) << 16;
        if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < in.size() ? table[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

std::string rgb(Colour c) { return Colour{c.r, c.g, c.b, 255}.toString(); }

std::string matrix(const Affine& m) {
    return "matrix(" + formatNumber(m.a) + " " + formatNumber(m.b) + " " + formatNumber(m.c) + " " +
           formatNumber(m.d) + " " + formatNumber(m.e) + " " + formatNumber(m.f) + ")";
}

std::string opacityAttr(const char* name, Colour c, double opacity) {
    double a = c.a / 255.0 * opacity;
    return a < 1 ? std::string(" ") + name + "=\"" + formatNumber(a) + "\"" : std::string();
}

} // namespace

SvgRenderer::SvgRenderer(double width, double height, std::optional<Colour> background) {
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\""
         << formatNumber(width) << "\" height=\"" << formatNumber(height) << "\" viewBox=\"0 0 " << formatNumber(width)
         << " " << formatNumber(height) << "\">\n";
    if (background)
        out_ << "  <rect width=\"100%\" height=\"100%\" fill=\"" << rgb(*background) << "\""
             << opacityAttr("fill-opacity", *background, 1) << "/>\n";
    groupsPerSave_.push_back(0);
}

void SvgRenderer::indent() {
    for (int i = 0; i < depth_; ++i) out_ << "  ";
}

void SvgRenderer::save() { groupsPerSave_.push_back(0); }

void SvgRenderer::restore() {
    if (groupsPerSave_.size() <= 1) return;
    for (int i = 0; i < groupsPerSave_.back(); ++i) {
        --depth_;
        indent();
        out_ << "</g>\n";
    }
    groupsPerSave_.pop_back();
}

void SvgRenderer::transform(const Affine& m) {
    indent();
    out_ << "<g transform=\"" << matrix(m) << "\">\n";
    ++depth_;
    ++groupsPerSave_.back();
}

void SvgRenderer::fillPath(const Path& path, Colour colour, double opacity) {
    indent();
    out_ << "<path d=\"" << path.toSvg() << "\" fill=\"" << rgb(colour) << "\" fill-rule=\"evenodd\""
         << opacityAttr("fill-opacity", colour, opacity) << "/>\n";
}

void SvgRenderer::strokePath(const Path& path, Colour colour, double width, double opacity) {
    indent();
    out_ << "<path d=\"" << path.toSvg() << "\" fill=\"none\" stroke=\"" << rgb(colour) << "\" stroke-width=\""
         << formatNumber(width) << "\" stroke-linejoin=\"round\" stroke-linecap=\"round\""
         << opacityAttr("stroke-opacity", colour, opacity) << "/>\n";
}

void SvgRenderer::drawImage(const RasterImage& image, const Affine& m, double opacity) {
    indent();
    out_ << "<image transform=\"" << matrix(m) << "\" width=\"" << image.width() << "\" height=\"" << image.height()
         << "\" preserveAspectRatio=\"none\"" << (opacity < 1 ? " opacity=\"" + formatNumber(opacity) + "\"" : "")
         << " xlink:href=\"data:image/png;base64," << base64(image.encodePng()) << "\"/>\n";
}

std::string SvgRenderer::finish() {
    while (groupsPerSave_.size() > 1) restore();
    for (int i = 0; i < groupsPerSave_.back(); ++i) {
        --depth_;
        indent();
        out_ << "</g>\n";
    }
    groupsPerSave_.back() = 0;
    out_ << "</svg>\n";
    return out_.str();
}

std::string renderSvg(const Pose& pose, double width, double height, const Affine& view,
                      std::optional<Colour> background) {
    SvgRenderer r(width, height, background);
    r.transform(view);
    drawPose(r, pose);
    return r.finish();
}

} // namespace chartoon
