#include <chartoon/error.hpp>
#include <chartoon/player/image_sequence_sink.hpp>
#include <chartoon/xml.hpp>

#include <cstdio>
#include <regex>

namespace chartoon::player {

namespace {
const std::regex numberSpec(R"(%0?\d*d)");
}

bool isImageSequencePattern(const std::string& output) { return std::regex_search(output, numberSpec); }

ImageSequenceSink::ImageSequenceSink(std::string pattern) : pattern_(std::move(pattern)) {
    auto count = std::distance(std::sregex_iterator(pattern_.begin(), pattern_.end(), numberSpec), std::sregex_iterator());
    std::string stripped = std::regex_replace(pattern_, numberSpec, "");
    if (count != 1 || stripped.find('%') != std::string::npos)
        throw Error("an image sequence needs exactly one frame number like %04d in its name, and no other %: '" + pattern_ + "'");
    const std::string ext = std::filesystem::path(pattern_).extension().string();
    if (ext == ".svg") svg_ = true;
    else if (ext != ".png") throw Error("image sequences are .png or .svg, not '" + ext + "'");
}

std::filesystem::path ImageSequenceSink::fileFor(std::size_t index) const {
    char buf[4096];
    // The pattern was checked to hold one number and no other conversion.
    std::snprintf(buf, sizeof buf, pattern_.c_str(), static_cast<int>(index));
    return buf;
}

void ImageSequenceSink::begin(const FrameFormat&) {
    auto dir = fileFor(0).parent_path();
    if (!dir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec) throw Error("cannot make the folder: " + ec.message(), dir.string());
    }
}

void ImageSequenceSink::write(std::size_t index, const RasterCanvas* pixels, const std::string* svg) {
    if (svg) writeFileAtomically(fileFor(index), *svg);
    else if (pixels) pixels->writePng(fileFor(index));
    if (written_++ == 0) first_ = index;
    last_ = index;
}

std::string ImageSequenceSink::describe() const {
    if (written_ == 0) return pattern_;
    if (written_ == 1) return fileFor(first_).string();
    return fileFor(first_).string() + " … " + fileFor(last_).filename().string();
}

} // namespace chartoon::player
