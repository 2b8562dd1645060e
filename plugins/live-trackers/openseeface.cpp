#include "openseeface.hpp"
#include "byte_reader.hpp"
#include "channel_match.hpp"

#include <cmath>
#include <string>

namespace chartoon::live {

namespace {
constexpr std::size_t landmarks = 68, points3d = 70, features = 14;

// Channel order: what the record holds, in its order, landmarks folded into their mean
// confidence (a map may gate on it); each feature keeps OpenSeeFace's own name.
enum Slot : std::size_t {
    Width, Height, EyeOpenRight, EyeOpenLeft, Success, FitError,
    QuatX, QuatY, QuatZ, QuatW, EulerX, EulerY, EulerZ, TransX, TransY, TransZ,
    Confidence, HeadPitch, HeadYaw, HeadRoll, FirstFeature, SlotCount = FirstFeature + features
};
} // namespace

const std::vector<std::string>& openSeeFaceChannels() {
    static const std::vector<std::string> names = {
        "width", "height", "eye_open_r", "eye_open_l", "success", "fit_error",
        "quaternion_x", "quaternion_y", "quaternion_z", "quaternion_w", "euler_x", "euler_y", "euler_z",
        "translation_x", "translation_y", "translation_z", "confidence", "head_pitch", "head_yaw", "head_roll",
        "eye_l", "eye_r", "eyebrow_steepness_l", "eyebrow_updown_l", "eyebrow_quirk_l", "eyebrow_steepness_r",
        "eyebrow_updown_r", "eyebrow_quirk_r", "mouth_corner_updown_l", "mouth_corner_inout_l",
        "mouth_corner_updown_r", "mouth_corner_inout_r", "mouth_open", "mouth_wide"};
    return names;
}

namespace {

double wrapDegrees(double a) {
    a = std::fmod(a, 360.0);
    if (a > 180) a -= 360;
    if (a <= -180) a += 360;
    return a;
}

class OpenSeeFaceDecoder final : public LiveDecoder {
public:
    OpenSeeFaceDecoder() : values_(SlotCount) {}

    LiveDecode decode(std::span<const unsigned char> packet, LiveFrameSink& sink, std::string* problem) override {
        auto fail = [&](LiveDecode d, std::string why) {
            if (problem) *problem = std::move(why);
            return d;
        };
        if (packet.empty()) return fail(LiveDecode::Truncated, "an empty packet");
        // Whatever its length, a datagram that is not whole records ends in one cut short: one
        // kind of drop, truncated, not truncated or malformed by how long it happens to be.
        if (const std::size_t cut = packet.size() % openSeeFaceRecordSize; cut != 0)
            return fail(LiveDecode::Truncated, "its last face record is cut short: " + std::to_string(cut) + " of " +
                                                   std::to_string(openSeeFaceRecordSize) + " bytes (after " +
                                                   std::to_string(packet.size() / openSeeFaceRecordSize) + " whole)");
        // Every record is checked before any is passed on: a datagram is taken whole or not at all.
        for (std::size_t at = 0; at < packet.size(); at += openSeeFaceRecordSize)
            if (const char* why = check(packet.subspan(at, openSeeFaceRecordSize))) return fail(LiveDecode::Malformed, why);
        for (std::size_t at = 0; at < packet.size(); at += openSeeFaceRecordSize) emit(packet.subspan(at, openSeeFaceRecordSize), sink);
        return LiveDecode::Frames;
    }

private:
    static const char* check(std::span<const unsigned char> record) {
        ByteReader r(record);
        double time = 0;
        std::int32_t id = 0;
        r.f64le(time);
        r.i32le(id);
        if (!std::isfinite(time)) return "a face record whose time is not a number";
        if (id < 0) return "a face record with a negative face id";
        float f = 0;
        for (int i = 0; i < 4; ++i) { // width, height, the eyes
            r.f32le(f);
            if (!std::isfinite(f)) return "a face record with a value that is not a number";
        }
        std::uint8_t success = 0;
        r.u8(success);
        if (success > 1) return "a face record whose success flag is neither 0 nor 1";
        while (r.left() > 0) {
            r.f32le(f);
            if (!std::isfinite(f)) return "a face record with a value that is not a number";
        }
        return nullptr;
    }

    void emit(std::span<const unsigned char> record, LiveFrameSink& sink) {
        ByteReader r(record);
        double time = 0;
        std::int32_t id = 0;
        float f = 0;
        std::uint8_t success = 0;
        auto next = [&] {
            r.f32le(f);
            return static_cast<double>(f);
        };
        r.f64le(time);
        r.i32le(id);
        values_[Width] = next();
        values_[Height] = next();
        values_[EyeOpenRight] = next();
        values_[EyeOpenLeft] = next();
        r.u8(success);
        values_[Success] = success;
        values_[FitError] = next();
        for (std::size_t s = QuatX; s <= TransZ; ++s) values_[s] = next();
        // The tracker's Euler angles are of a frame with the image's axes swapped (it keeps
        // landmarks as row, column): turned the way OpenSeeFace's own Unity receiver turns
        // them, a face looking into the camera is 0, 0, 0.
        values_[HeadPitch] = wrapDegrees(-(values_[EulerX] + 180));
        values_[HeadYaw] = wrapDegrees(-values_[EulerY]);
        values_[HeadRoll] = wrapDegrees(values_[EulerZ] - 90);
        if (!success) // no pose was found: it says nothing of the head
            for (std::size_t s = QuatX; s <= HeadRoll; ++s)
                if (s != Confidence) values_[s] = std::nan("");
        double confidence = 0;
        for (std::size_t i = 0; i < landmarks; ++i) confidence += next();
        values_[Confidence] = confidence / landmarks;
        r.skip(4 * (2 * landmarks + 3 * points3d));
        for (std::size_t i = 0; i < features; ++i) values_[FirstFeature + i] = next();
        subject_ = std::to_string(id);
        LiveFrame out;
        out.subject = subject_;
        out.channels = &openSeeFaceChannels();
        out.layout = 1;
        out.values = values_;
        out.time = time;
        sink.frame(out);
    }

    std::vector<double> values_;
    std::string subject_;
};

class OpenSeeFaceEncoder final : public LiveEncoder {
public:
    explicit OpenSeeFaceEncoder(std::vector<int> source) : source_(std::move(source)) {}

    void encode(double time, std::span<const double> values, std::vector<std::vector<unsigned char>>& packets) override {
        auto slot = [&](std::size_t s, double rest) {
            const int c = source_[s];
            const double v = c >= 0 && static_cast<std::size_t>(c) < values.size() ? values[static_cast<std::size_t>(c)] : rest;
            return static_cast<float>(std::isfinite(v) ? v : rest);
        };
        packets.resize(1);
        auto& p = packets[0];
        p.clear();
        ByteWriter w(p);
        w.f64le(time);
        w.u32le(0);
        w.f32le(slot(Width, 640));
        w.f32le(slot(Height, 480));
        w.f32le(slot(EyeOpenRight, 1));
        w.f32le(slot(EyeOpenLeft, 1));
        w.u8(slot(Success, 1) >= 0.5f ? 1 : 0);
        w.f32le(slot(FitError, 0));
        w.f32le(slot(QuatX, 0));
        w.f32le(slot(QuatY, 0));
        w.f32le(slot(QuatZ, 0));
        w.f32le(slot(QuatW, 1));
        // Head angles, when the file has them, become the tracker's raw Euler angles.
        const bool head = source_[HeadPitch] >= 0 || source_[HeadYaw] >= 0 || source_[HeadRoll] >= 0;
        w.f32le(head ? static_cast<float>(-slot(HeadPitch, 0) - 180) : slot(EulerX, -180));
        w.f32le(head ? -slot(HeadYaw, 0) : slot(EulerY, 0));
        w.f32le(head ? slot(HeadRoll, 0) + 90 : slot(EulerZ, 90));
        for (std::size_t s = TransX; s <= TransZ; ++s) w.f32le(slot(s, 0));
        const float confidence = slot(Confidence, 1);
        for (std::size_t i = 0; i < landmarks; ++i) w.f32le(confidence);
        for (std::size_t i = 0; i < 2 * landmarks + 3 * points3d; ++i) w.f32le(0);
        for (std::size_t i = 0; i < features; ++i) w.f32le(slot(FirstFeature + i, 0));
    }

private:
    std::vector<int> source_;
};

} // namespace

LiveSourceType openSeeFaceLiveSource() {
    LiveSourceType t;
    t.id = "live.openseeface";
    t.protocol = "openseeface";
    t.displayName = "OpenSeeFace (facetracker's UDP packets: eyes, brows, mouth features, head pose)";
    t.transports = {"udp"};
    t.defaultPort = 11573;
    t.createDecoder = [] { return std::make_unique<OpenSeeFaceDecoder>(); };
    t.createEncoder = [](const std::vector<std::string>& channels, Diagnostics* warnings) -> std::unique_ptr<LiveEncoder> {
        return std::make_unique<OpenSeeFaceEncoder>(matchChannels(openSeeFaceChannels(), channels, "OpenSeeFace", warnings));
    };
    return t;
}

} // namespace chartoon::live
