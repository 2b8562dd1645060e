// Reads the ascii protocol: a header row names the channels, then rows of values follow; or
// lines of id=value pairs. A datagram may hold several lines; over TCP each line comes alone.
#include "ascii_protocol.hpp"
#include "ascii_text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace chartoon::live {
namespace {

constexpr double unset = std::numeric_limits<double>::quiet_NaN();

class AsciiDecoder final : public LiveDecoder {
public:
    LiveDecode decode(std::span<const unsigned char> packet, LiveFrameSink& sink, std::string* problem) override {
        const std::string_view text(reinterpret_cast<const char*>(packet.data()), packet.size());
        bool framed = false;
        std::size_t start = 0;
        while (start < text.size()) {
            auto end = text.find('\n', start);
            if (end == std::string_view::npos) end = text.size();
            const auto line = text.substr(start, end - start);
            start = end + 1;
            std::string why;
            switch (readLine(line, sink, why)) {
            case Line::Frame: framed = true; break;
            case Line::Other: break;
            case Line::Bad:
                if (problem) *problem = std::move(why);
                return LiveDecode::Malformed;
            }
        }
        return framed ? LiveDecode::Frames : LiveDecode::Consumed;
    }

private:
    enum class Line { Frame, Other, Bad };

    // A cell as a message quotes it: at most 40 bytes, cut between UTF-8 characters (the
    // overlay draws messages, and Cairo draws nothing of text that is not UTF-8).
    static std::string cut(std::string_view cell) {
        if (cell.size() <= 40) return std::string(cell);
        std::size_t n = 40;
        while (n > 0 && (static_cast<unsigned char>(cell[n]) & 0xC0) == 0x80) --n;
        return std::string(cell.substr(0, n)) + "…";
    }

    static std::string notAValue(std::string_view cell) {
        const auto like = numberLike(cell);
        if (like && !like->empty()) return "'" + cut(cell) + "' is not a number: " + *like;
        return "'" + cut(cell) + "' is not a number";
    }

    Line readLine(std::string_view line, LiveFrameSink& sink, std::string& why) {
        // A UTF-8 byte order mark, as some editors and .NET writers start their text with.
        if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
        // A carriage return ends a line (CRLF); anywhere else it is a control character.
        for (std::size_t i = 0; i < line.size(); ++i) {
            const auto c = static_cast<unsigned char>(line[i]);
            if ((c < 0x20 && c != '\t' && !(c == '\r' && i + 1 == line.size())) || c == 0x7f) {
                static const char hex[] = "0123456789abcdef";
                const std::string at = " at character " + std::to_string(i + 1) + " of a line";
                if (c == '\r') return bad(why, "a carriage return inside a line (only \\r\\n ends one)" + at);
                return bad(why, std::string("a control character (0x") + hex[c >> 4] + hex[c & 15] + ")" + at);
            }
        }
        if (!isUtf8(line)) return bad(why, "a line that is not UTF-8 text");
        if (!splitCells(line, cells_, maxChannels + 2)) return bad(why, "more than " + std::to_string(maxChannels) + " cells in a line");
        if (cells_.empty() || cells_.front().front() == '#') return Line::Other;
        if (cells_.front().find('=') != std::string_view::npos) return pairs(sink, why);
        if (cells_.front() == "-" || parseNumber(cells_.front())) return row(sink, why);
        return header(why);
    }

    Line header(std::string& why) {
        std::vector<std::string> names;
        std::vector<int> columns;
        int frameCell = -1, timeCell = -1;
        std::map<std::string, int, std::less<>> index;
        for (std::size_t i = 0; i < cells_.size(); ++i) {
            const auto c = cells_[i];
            if (i == 0 && c == "frame") { frameCell = 0; columns.push_back(-1); continue; }
            if (i <= 1 && c == "time" && timeCell < 0) { timeCell = static_cast<int>(i); columns.push_back(-1); continue; }
            if (const auto name = channelNameProblem(c); !name.empty()) return bad(why, "'" + cut(c) + "' cannot be a channel name: " + name);
            // A row whose first cell is not a number this protocol reads (nan, 1,5) would
            // otherwise become a header of numbers, silently.
            if (const auto like = numberLike(c)) {
                if (!like->empty()) return bad(why, "'" + cut(c) + "' is neither a channel name nor a number: " + *like);
                return bad(why, "'" + cut(c) + "' reads as a number, not a channel name (is it a row of values? its first cell '" + cut(cells_.front()) +
                                    "' is not a number)");
            }
            if (index.count(c)) return bad(why, "channel '" + std::string(c) + "' is named twice in the header");
            index.emplace(std::string(c), static_cast<int>(names.size()));
            columns.push_back(static_cast<int>(names.size()));
            names.emplace_back(c);
        }
        if (names.empty()) return bad(why, "a header that names no channel");
        if (names.size() > maxChannels) return bad(why, "more than " + std::to_string(maxChannels) + " channels");
        haveHeader_ = true;
        frameCell_ = frameCell;
        timeCell_ = timeCell;
        columns_ = std::move(columns);
        if (names != channels_) {
            channels_ = std::move(names);
            index_ = std::move(index);
            values_.assign(channels_.size(), unset);
            ++layout_;
        }
        return Line::Other;
    }

    Line row(LiveFrameSink& sink, std::string& why) {
        if (!haveHeader_) return bad(why, "a row of values before any header naming the channels");
        if (cells_.size() != columns_.size())
            return bad(why, "a row of " + std::to_string(cells_.size()) + (cells_.size() == 1 ? " value" : " values") + " under a header of " +
                                std::to_string(columns_.size()));
        std::fill(values_.begin(), values_.end(), unset);
        double time = unset;
        for (std::size_t i = 0; i < cells_.size(); ++i) {
            double v = unset;
            if (cells_[i] != "-") {
                auto n = parseNumber(cells_[i]);
                if (!n) return bad(why, notAValue(cells_[i]));
                v = *n;
            }
            if (static_cast<int>(i) == timeCell_) time = v;
            else if (columns_[i] >= 0) values_[static_cast<std::size_t>(columns_[i])] = v;
        }
        emit(sink, time);
        return Line::Frame;
    }

    Line pairs(LiveFrameSink& sink, std::string& why) {
        pending_.clear();
        double time = unset;
        for (const auto c : cells_) {
            const auto eq = c.find('=');
            if (eq == std::string_view::npos || eq == 0) return bad(why, "'" + cut(c) + "' is not id=value");
            const auto id = c.substr(0, eq);
            auto v = parseNumber(c.substr(eq + 1));
            if (!v) return bad(why, notAValue(c.substr(eq + 1)) + " (in " + cut(id) + "=…)");
            if (id == "time") { time = *v; continue; }
            if (const auto name = channelNameProblem(id); !name.empty()) return bad(why, "'" + cut(id) + "' cannot be a channel name: " + name);
            if (numberLike(id)) return bad(why, "'" + cut(id) + "' reads as a number, not a channel name");
            pending_.emplace_back(id, *v);
        }
        // A channel given twice in one line, as a header naming one twice, is refused.
        ids_.clear();
        for (const auto& [id, v] : pending_) ids_.push_back(id);
        std::sort(ids_.begin(), ids_.end());
        if (const auto twice = std::adjacent_find(ids_.begin(), ids_.end()); twice != ids_.end())
            return bad(why, "channel '" + cut(*twice) + "' is given twice in the line");
        // New ids join the layout only once the whole line has been read.
        for (const auto& [id, v] : pending_) {
            if (index_.count(id)) continue;
            if (channels_.size() == maxChannels) return bad(why, "more than " + std::to_string(maxChannels) + " channels");
            index_.emplace(std::string(id), static_cast<int>(channels_.size()));
            channels_.emplace_back(id);
            ++layout_;
        }
        values_.assign(channels_.size(), unset);
        for (const auto& [id, v] : pending_) values_[static_cast<std::size_t>(index_.find(id)->second)] = v;
        emit(sink, time);
        return Line::Frame;
    }

    void emit(LiveFrameSink& sink, double time) {
        LiveFrame f;
        f.channels = &channels_;
        f.layout = layout_;
        f.values = values_;
        f.time = time;
        sink.frame(f);
    }

    static Line bad(std::string& why, std::string text) {
        why = std::move(text);
        return Line::Bad;
    }

    std::vector<std::string_view> cells_;
    std::vector<std::pair<std::string_view, double>> pending_;
    std::vector<std::string_view> ids_; // the line's ids, sorted to find one given twice
    std::vector<std::string> channels_;
    std::map<std::string, int, std::less<>> index_;
    std::vector<int> columns_; // per header cell: its channel, -1 for frame and time
    std::vector<double> values_;
    int frameCell_ = -1, timeCell_ = -1;
    bool haveHeader_ = false;
    std::uint64_t layout_ = 0;
};

} // namespace

std::unique_ptr<LiveDecoder> makeAsciiDecoder() { return std::make_unique<AsciiDecoder>(); }

} // namespace chartoon::live
