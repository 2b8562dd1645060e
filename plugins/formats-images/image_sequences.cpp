#include "image_sequences.hpp"

#include <chartoon/cairo_renderer.hpp>
#include <chartoon/error.hpp>
#include <chartoon/svg_renderer.hpp>
#include <chartoon/xml.hpp>

#include <atomic>

namespace chartoon::formats {
namespace {

class SequenceWriter final : public FrameWriter {
public:
    SequenceWriter(std::string pattern, bool svg, const ExportFormat& format) : pattern_(std::move(pattern)), svg_(svg), format_(format) {
        const auto dir = sequenceFile(pattern_, 0).parent_path();
        if (!dir.empty()) {
            std::error_code ec;
            std::filesystem::create_directories(dir, ec);
            if (ec) throw Error("cannot make the folder: " + ec.message(), dir.string());
        }
    }

    // The file itself, on the worker: frames are independent of one another. A link where a
    // frame goes is replaced by the frame, never written through: the folder a sequence
    // fills is the program's to write, what its links point to is not.
    std::shared_ptr<void> prepare(const ExportFrame& f) const override {
        const auto file = sequenceFile(pattern_, f.index);
        std::error_code ec;
        if (std::filesystem::is_symlink(std::filesystem::symlink_status(file, ec)) && std::filesystem::remove(file, ec)) ++linksReplaced_;
        if (svg_) writeFileAtomically(file, renderSvg(*f.pose, format_.width, format_.height, format_.view, format_.background));
        else f.pixels->writePng(file);
        return nullptr;
    }

    void write(const ExportFrame& f, std::shared_ptr<void>) override {
        if (written_++ == 0) first_ = f.index;
        last_ = f.index;
    }

    void finish() override {}

    std::string describe() const override {
        if (written_ == 0) return pattern_;
        std::string d = written_ == 1 ? sequenceFile(pattern_, first_).string()
                                      : sequenceFile(pattern_, first_).string() + " … " + sequenceFile(pattern_, last_).filename().string();
        // Frames of a longer earlier export stay (a folder is not ours to empty); say so, so
        // that whatever reads the sequence next is not handed both.
        std::error_code ec;
        const auto after = sequenceFile(pattern_, last_ + 1);
        if (std::filesystem::exists(after, ec))
            d += " (" + after.filename().string() + " and on are left from an earlier export)";
        if (const std::size_t links = linksReplaced_)
            d += " (" + std::to_string(links) + (links == 1 ? " link" : " links") + " where frames go replaced by the frames; what they pointed to is left alone)";
        return d;
    }

private:
    std::string pattern_;
    bool svg_;
    ExportFormat format_;
    std::size_t written_ = 0, first_ = 0, last_ = 0;
    mutable std::atomic<std::size_t> linksReplaced_{0};
};

ExporterType sequence(bool svg) {
    ExporterType t;
    t.id = svg ? "images.svg-sequence" : "images.png-sequence";
    t.displayName = svg ? "SVG image per frame" : "PNG image per frame";
    t.extensions = {svg ? ".svg" : ".png"};
    t.sequence = true;
    t.needsPose = svg;
    t.needsPixels = !svg;
    t.open = [svg](const std::filesystem::path& target, const ExportFormat& format) -> std::unique_ptr<FrameWriter> {
        return std::make_unique<SequenceWriter>(target.string(), svg, format);
    };
    return t;
}

} // namespace

ExporterType pngSequenceExporter() { return sequence(false); }
ExporterType svgSequenceExporter() { return sequence(true); }

} // namespace chartoon::formats
