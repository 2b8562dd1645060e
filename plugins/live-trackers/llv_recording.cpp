#include "llv_recording.hpp"
#include "live_link.hpp"

#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/xml.hpp>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace chartoon::live {

namespace {

constexpr std::uint64_t maxUnzipped = std::uint64_t(1) << 30; // a recording larger than 1 GiB is refused
// A Live Link Face datagram is a few hundred bytes; a UDP datagram holds at most this many.
constexpr std::uint32_t maxDatagram = 65507;
// Rows of the movie made from a recording, as for any movie script (61 values a row: about
// 500 MB at most).
constexpr std::size_t maxRows = limits::frameCount;

// The unzipped stream, read in exact amounts, with the running total checked before each read.
class GzipStream {
public:
    explicit GzipStream(const std::filesystem::path& file) : file_(file), in_(gzopen(file.c_str(), "rb"), gzclose) {
        if (!in_) throw Error("cannot open the recording", file.string());
        gzbuffer(in_.get(), 1 << 16);
        // zlib reads a file that is not gzip as it is: an LLV recording always is gzip.
        unsigned char first = 0;
        const int n = gzread(in_.get(), &first, 1);
        if (n == 1 && gzdirect(in_.get())) throw Error("not an LLV recording: it is not a gzip file", file.string());
        if (n == 1 && gzungetc(first, in_.get()) < 0) throw Error("the recording is not a readable gzip file", file.string());
    }
    // Reads n bytes; false when the stream ends first (`got` says how many came).
    bool read(unsigned char* into, std::size_t n, std::size_t& got) {
        got = 0;
        if (total_ + n > maxUnzipped) throw Error("the recording unzips to more than 1 GiB", file_.string());
        while (got < n) {
            const int r = gzread(in_.get(), into + got, static_cast<unsigned>(std::min<std::size_t>(n - got, 1u << 30)));
            if (r < 0) throw Error("the recording is not a readable gzip file", file_.string());
            if (r == 0) break;
            got += static_cast<std::size_t>(r);
        }
        total_ += got;
        return got == n;
    }
    std::uint64_t total() const { return total_; }
    // Whether anything is left after what was read (one byte is tried).
    bool more() {
        unsigned char c;
        std::size_t got = 0;
        if (total_ + 1 > maxUnzipped) return true;
        return !read(&c, 1, got) ? got > 0 : true;
    }

private:
    std::filesystem::path file_;
    std::unique_ptr<std::remove_pointer_t<gzFile>, int (*)(gzFile)> in_;
    std::uint64_t total_ = 0;
};

std::uint32_t bigEndian(const unsigned char* b) {
    return (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | b[3];
}

// Collects decoded frames in order.
struct Collector final : LiveFrameSink {
    std::vector<double> frameTimes;
    std::vector<std::vector<double>> rows;
    double rate = 0;
    void frame(const LiveFrame& f) override {
        rows.emplace_back(f.values.begin(), f.values.end());
        frameTimes.push_back(f.time);
    }
};

} // namespace

void readLlvDatagrams(const std::filesystem::path& file, const std::function<void(std::span<const unsigned char>)>& datagram) {
    GzipStream in(file);
    const std::string name = file.string();
    unsigned char head[5];
    std::size_t got = 0;
    if (!in.read(head, 5, got)) throw Error("the recording ends before its frame count", name);
    const std::uint32_t count = bigEndian(head + 1);
    // Packets without a face are recorded too, but not more than one a frame.
    if (count > 2 * maxRows)
        throw Error("the recording says it holds " + std::to_string(count) + " datagrams, more than a movie of " + std::to_string(maxRows) + " frames takes", name);
    std::vector<unsigned char> buffer;
    for (std::uint32_t i = 0; i < count; ++i) {
        unsigned char size[4];
        if (!in.read(size, 4, got))
            throw Error("the recording ends in frame " + std::to_string(i + 1) + " of " + std::to_string(count) + " (its size)", name);
        const std::uint32_t n = bigEndian(size);
        if (n > maxDatagram)
            throw Error("frame " + std::to_string(i + 1) + " of the recording says it is " + std::to_string(n) + " bytes, more than any datagram (" +
                            std::to_string(maxDatagram) + ")",
                        name);
        buffer.resize(n);
        if (!in.read(buffer.data(), n, got)) throw Error("the recording ends in frame " + std::to_string(i + 1) + " of " + std::to_string(count), name);
        datagram(std::span<const unsigned char>(buffer.data(), n));
    }
    if (in.more()) throw Error("bytes after the recording's " + std::to_string(count) + " frames", name);
}

ImporterType llvRecordingImporter() {
    ImporterType t;
    t.id = "livelink.llv";
    t.displayName = "Live Link Face packets recorded by LLV (.gesichter)";
    t.extensions = {".gesichter"};
    t.sniff = [](const std::filesystem::path&, std::string_view head) {
        return head.size() >= 2 && static_cast<unsigned char>(head[0]) == 0x1f && static_cast<unsigned char>(head[1]) == 0x8b;
    };
    t.read = [](const std::filesystem::path& file, Diagnostics* warnings) {
        auto decoder = liveLinkLiveSource().createDecoder();
        Collector c;
        std::size_t dropped = 0, noFace = 0, datagrams = 0;
        std::string firstProblem;
        readLlvDatagrams(file, [&](std::span<const unsigned char> datagram) {
            ++datagrams;
            std::string problem;
            const auto d = decoder->decode(datagram, c, &problem);
            if (d == LiveDecode::Consumed) ++noFace;
            if (d == LiveDecode::Malformed || d == LiveDecode::Truncated) {
                if (firstProblem.empty()) firstProblem = "frame " + std::to_string(datagrams) + ": " + problem;
                ++dropped;
            }
            if (c.rows.size() > maxRows) throw Error("the recording holds more than " + std::to_string(maxRows) + " frames", file.string());
        });
        if (c.rows.empty())
            throw Error("no Live Link Face frame in the recording" + (firstProblem.empty() ? std::string() : " (" + firstProblem + ")"), file.string());
        if (warnings && dropped)
            warnings->warn(Error(std::to_string(dropped) + " of " + std::to_string(datagrams) + " recorded packets are not Live Link Face frames and were left out (" +
                                     firstProblem + ")",
                                 file.string()));
        // Frames by the sender's frame time, at the stream's rate: a frame the phone skipped
        // holds the one before (a movie script has every frame).
        MovieScript m;
        m.columns = liveLinkChannels();
        const double first = c.frameTimes.front();
        double rate = 60;
        if (c.frameTimes.size() > 1 && std::isfinite(first)) {
            // The rate is the reciprocal of the most common step between frame times.
            std::vector<double> steps;
            for (std::size_t i = 1; i < c.frameTimes.size(); ++i) steps.push_back(c.frameTimes[i] - c.frameTimes[i - 1]);
            std::sort(steps.begin(), steps.end());
            const double step = steps[steps.size() / 2];
            if (step > 1e-4 && step < 1) rate = std::round(1 / step);
        }
        m.fps = rate;
        for (std::size_t i = 0; i < c.rows.size(); ++i) {
            auto& row = c.rows[i];
            for (auto& v : row)
                if (std::isnan(v)) v = 0;
            std::size_t index = m.rows.size();
            if (std::isfinite(first) && std::isfinite(c.frameTimes[i])) {
                const double k = std::round((c.frameTimes[i] - first) * rate);
                // A frame time far ahead (a clock jump, or a hostile file) would fill a gap of
                // millions of rows: a movie longer than any movie script is refused.
                if (k >= static_cast<double>(maxRows))
                    throw Error("frame " + std::to_string(i + 1) + " of the recording comes " + formatNumber(k) +
                                    " frames after the first, more than a movie holds (" + std::to_string(maxRows) + ")",
                                file.string());
                if (k >= 0) index = static_cast<std::size_t>(k);
            }
            if (index < m.rows.size()) continue; // a repeated or earlier frame: the first one stands
            while (m.rows.size() < index) m.rows.push_back(m.rows.empty() ? row : m.rows.back());
            m.rows.push_back(std::move(row));
        }
        m.comments.push_back("# " + std::to_string(c.rows.size()) + " Live Link Face frames recorded by LLV" +
                             (noFace ? ", " + std::to_string(noFace) + " packets without a face" : std::string()));
        ImportedData d;
        d.frames = std::move(m);
        return d;
    };
    return t;
}

} // namespace chartoon::live
