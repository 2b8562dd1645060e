#include "live_link.hpp"
#include "byte_reader.hpp"
#include "channel_match.hpp"

#include <chartoon/error.hpp>

#include <cmath>

namespace chartoon::live {

const std::vector<std::string>& liveLinkChannels() {
    static const std::vector<std::string> names = {
        "EyeBlinkLeft", "EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft", "EyeLookUpLeft", "EyeSquintLeft",
        "EyeWideLeft", "EyeBlinkRight", "EyeLookDownRight", "EyeLookInRight", "EyeLookOutRight", "EyeLookUpRight",
        "EyeSquintRight", "EyeWideRight", "JawForward", "JawLeft", "JawRight", "JawOpen", "MouthClose", "MouthFunnel",
        "MouthPucker", "MouthLeft", "MouthRight", "MouthSmileLeft", "MouthSmileRight", "MouthFrownLeft",
        "MouthFrownRight", "MouthDimpleLeft", "MouthDimpleRight", "MouthStretchLeft", "MouthStretchRight",
        "MouthRollLower", "MouthRollUpper", "MouthShrugLower", "MouthShrugUpper", "MouthPressLeft", "MouthPressRight",
        "MouthLowerDownLeft", "MouthLowerDownRight", "MouthUpperUpLeft", "MouthUpperUpRight", "BrowDownLeft",
        "BrowDownRight", "BrowInnerUp", "BrowOuterUpLeft", "BrowOuterUpRight", "CheekPuff", "CheekSquintLeft",
        "CheekSquintRight", "NoseSneerLeft", "NoseSneerRight", "TongueOut", "HeadYaw", "HeadPitch", "HeadRoll",
        "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll", "RightEyeYaw", "RightEyePitch", "RightEyeRoll"};
    return names;
}

namespace {

constexpr std::uint32_t maxText = 1024; // a device id or subject name longer than this is not Live Link
constexpr double senderRate = 60;       // what `chartoon send` stamps its frames with

class LiveLinkDecoder final : public LiveDecoder {
public:
    LiveLinkDecoder() : values_(liveLinkChannels().size()) {}

    LiveDecode decode(std::span<const unsigned char> packet, LiveFrameSink& sink, std::string* problem) override {
        auto fail = [&](LiveDecode d, const std::string& why) {
            if (problem) *problem = why;
            return d;
        };
        ByteReader r(packet);
        std::uint8_t version = 0, count = 0;
        std::uint32_t deviceLength = 0, subjectLength = 0;
        std::string_view device, subject;
        std::int32_t frame = 0, numerator = 0, denominator = 0;
        float subframe = 0;
        if (!r.u8(version)) return fail(LiveDecode::Truncated, "an empty packet");
        // Versions before 6 laid the packet out differently (a timestamp, no device id); the
        // app sends 6.
        if (version != 6) return fail(LiveDecode::Malformed, "not a version 6 Live Link Face packet");
        if (!r.u32be(deviceLength)) return fail(LiveDecode::Truncated, "the packet ends in the device id's length");
        if (deviceLength > maxText) return fail(LiveDecode::Malformed, "a device id of more than 1024 bytes");
        if (!r.bytes(deviceLength, device)) return fail(LiveDecode::Truncated, "the packet ends in the device id");
        if (!r.u32be(subjectLength)) return fail(LiveDecode::Truncated, "the packet ends in the subject name's length");
        if (subjectLength > maxText) return fail(LiveDecode::Malformed, "a subject name of more than 1024 bytes");
        if (!r.bytes(subjectLength, subject)) return fail(LiveDecode::Truncated, "the packet ends in the subject name");
        if (!r.i32be(frame) || !r.f32be(subframe) || !r.i32be(numerator) || !r.i32be(denominator))
            return fail(LiveDecode::Truncated, "the packet ends in the frame time");
        // The app sends the header and frame time alone while it has lost the face: no frame.
        if (r.left() == 0) return LiveDecode::Consumed;
        r.u8(count);
        // The app sends 61 values, or the 52 blendshapes alone: another count is no Live Link Face
        // packet (a blendshape taken for another would move the wrong part of the face).
        if (count != values_.size() && count != 52)
            return fail(LiveDecode::Malformed, "a Live Link Face packet holds 61 values (52 without the rotations), not " + std::to_string(count));
        if (r.left() < 4u * count) return fail(LiveDecode::Truncated, "the packet ends in the blendshapes");
        if (r.left() > 4u * count) return fail(LiveDecode::Malformed, "bytes after the blendshapes");
        for (std::size_t i = 0; i < count; ++i) {
            float v = 0;
            r.f32be(v);
            if (!std::isfinite(v)) return fail(LiveDecode::Malformed, "a blendshape that is not a number");
            values_[i] = v;
        }
        // An older app sends the 52 blendshapes alone: the rotations are not said.
        for (std::size_t i = count; i < values_.size(); ++i) values_[i] = std::nan("");
        LiveFrame f;
        subject_.assign(subject);
        f.subject = subject_;
        f.channels = &liveLinkChannels();
        f.layout = 1;
        f.values = values_;
        // A sub-frame is a fraction of a frame; one outside [0, 1) (LLV's test streams count
        // it up past 2) is not, and is left out.
        const double fraction = subframe >= 0 && subframe < 1 ? static_cast<double>(subframe) : 0.0;
        f.time = numerator > 0 && denominator > 0 ? (frame + fraction) * denominator / numerator : std::nan("");
        sink.frame(f);
        return LiveDecode::Frames;
    }

private:
    std::vector<double> values_;
    std::string subject_;
};

class LiveLinkEncoder final : public LiveEncoder {
public:
    explicit LiveLinkEncoder(std::vector<int> source) : source_(std::move(source)) {}

    void encode(double time, std::span<const double> values, std::vector<std::vector<unsigned char>>& packets) override {
        packets.resize(1);
        auto& p = packets[0];
        p.clear();
        ByteWriter w(p);
        const std::string_view device = "CHARTOON-SEND", subject = "chartoon";
        w.u8(6);
        w.u32be(static_cast<std::uint32_t>(device.size()));
        w.text(device);
        w.u32be(static_cast<std::uint32_t>(subject.size()));
        w.text(subject);
        const double frames = std::max(0.0, time) * senderRate;
        const double whole = std::floor(frames);
        w.u32be(static_cast<std::uint32_t>(static_cast<std::int64_t>(whole)));
        w.f32be(static_cast<float>(frames - whole));
        w.u32be(static_cast<std::uint32_t>(senderRate));
        w.u32be(1);
        w.u8(static_cast<std::uint8_t>(source_.size()));
        for (int s : source_) {
            const double v = s >= 0 && static_cast<std::size_t>(s) < values.size() ? values[static_cast<std::size_t>(s)] : 0;
            w.f32be(std::isfinite(v) ? static_cast<float>(v) : 0.0f);
        }
    }

private:
    std::vector<int> source_;
};

} // namespace

LiveSourceType liveLinkLiveSource() {
    LiveSourceType t;
    t.id = "live.livelink";
    t.protocol = "livelink";
    t.displayName = "Live Link Face (the iPhone app's UDP stream: 52 blendshapes, head and eye rotations)";
    t.transports = {"udp"};
    t.defaultPort = 11111;
    t.createDecoder = [] { return std::make_unique<LiveLinkDecoder>(); };
    t.createEncoder = [](const std::vector<std::string>& channels, Diagnostics* warnings) -> std::unique_ptr<LiveEncoder> {
        return std::make_unique<LiveLinkEncoder>(matchChannels(liveLinkChannels(), channels, "Live Link Face", warnings));
    };
    return t;
}

} // namespace chartoon::live
