// Reads VMC: /VMC/Ext/Blend/Val names a blendshape and its value, /VMC/Ext/Blend/Apply makes
// the values given since the last Apply one frame; /VMC/Ext/Bone/Pos of the head, neck and
// eyes becomes yaw, pitch and roll channels, passed on with the next Apply (or at the end
// of a datagram that has none). Other addresses are read and ignored.
#include "osc_packet.hpp"
#include "rotation.hpp"
#include "vmc_protocol.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <string>

namespace chartoon::live {

bool isFaceBone(std::string_view bone) {
    return bone == "Head" || bone == "Neck" || bone == "LeftEye" || bone == "RightEye";
}

namespace {

constexpr std::size_t maxChannels = 1024;
constexpr double unset = std::numeric_limits<double>::quiet_NaN();

// liblo's arguments point into the message, at OSC's 4-byte alignment: a double or an
// lo_arg (8-byte aligned) read through such a pointer is undefined behaviour, so the bytes
// are copied out (UBSan found this).
double number(lo_type t, const lo_arg* a) {
    const void* at = a;
    switch (t) {
    case LO_FLOAT: {
        float f;
        std::memcpy(&f, at, sizeof f);
        return f;
    }
    case LO_DOUBLE: {
        double d;
        std::memcpy(&d, at, sizeof d);
        return d;
    }
    case LO_INT32: {
        std::int32_t i;
        std::memcpy(&i, at, sizeof i);
        return i;
    }
    default: return unset;
    }
}

const char* text(const lo_arg* a) { return reinterpret_cast<const char*>(a); }

class VmcDecoder final : public LiveDecoder {
public:
    LiveDecode decode(std::span<const unsigned char> packet, LiveFrameSink& sink, std::string* problem) override {
        framed_ = false;
        bad_.clear();
        std::string fault;
        const bool ok = forEachOscMessage(packet, [&](const char* path, lo_message m) { if (bad_.empty()) message(path, m, sink); }, fault);
        if (!ok || !bad_.empty()) {
            if (problem) *problem = ok ? bad_ : fault;
            return LiveDecode::Malformed;
        }
        if (bonesPending_) emit(sink);
        return framed_ ? LiveDecode::Frames : LiveDecode::Consumed;
    }

private:
    void message(const char* path, lo_message m, LiveFrameSink& sink) {
        const char* types = lo_message_get_types(m);
        lo_arg** argv = lo_message_get_argv(m);
        const int argc = lo_message_get_argc(m);
        if (std::strcmp(path, "/VMC/Ext/Blend/Val") == 0) {
            // The type tells a name and a number from other arguments; a NaN float is a number's
            // type with no number in it, said as such.
            if (argc != 2 || types[0] != LO_STRING || std::strchr("fdi", types[1]) == nullptr)
                return fail("/VMC/Ext/Blend/Val takes a name and a number");
            const double v = number(static_cast<lo_type>(types[1]), argv[1]);
            if (!std::isfinite(v)) return fail("a blendshape value that is not a finite number (NaN or infinite)");
            set(text(argv[0]), v);
        } else if (std::strcmp(path, "/VMC/Ext/Blend/Apply") == 0) {
            emit(sink);
        } else if (std::strcmp(path, "/VMC/Ext/Bone/Pos") == 0) {
            if (argc != 8 || types[0] != LO_STRING) return fail("/VMC/Ext/Bone/Pos takes a name and seven numbers");
            Quaternion q;
            double* parts[] = {&q.x, &q.y, &q.z, &q.w};
            for (int i = 0; i < 4; ++i) {
                *parts[i] = number(static_cast<lo_type>(types[4 + i]), argv[4 + i]);
                if (!std::isfinite(*parts[i])) return fail("a bone rotation that is not a number");
            }
            const std::string_view bone = text(argv[0]);
            if (!isFaceBone(bone)) return;
            const auto a = toYawPitchRoll(q);
            const std::string b(bone);
            set(b + ".yaw", a.yaw);
            set(b + ".pitch", a.pitch);
            set(b + ".roll", a.roll);
            bonesPending_ = true;
        } else if (std::strcmp(path, "/VMC/Ext/T") == 0) {
            if (argc == 1) time_ = number(static_cast<lo_type>(types[0]), argv[0]);
        }
    }

    void set(std::string_view name, double v) {
        auto it = index_.find(name);
        if (it == index_.end()) {
            if (channels_.size() == maxChannels) return fail("more than 1024 blendshapes and bones");
            if (name.empty() || name.size() > 256) return fail("a blendshape name that is empty or longer than 256 bytes");
            it = index_.emplace(std::string(name), channels_.size()).first;
            channels_.emplace_back(name);
            values_.push_back(unset);
            ++layout_;
        }
        values_[it->second] = v;
    }

    void emit(LiveFrameSink& sink) {
        LiveFrame f;
        f.channels = &channels_;
        f.layout = layout_;
        f.values = values_;
        f.time = time_;
        sink.frame(f);
        std::fill(values_.begin(), values_.end(), unset);
        framed_ = true;
        bonesPending_ = false;
    }

    void fail(const char* why) {
        if (bad_.empty()) bad_ = why;
    }

    std::vector<std::string> channels_;
    std::map<std::string, std::size_t, std::less<>> index_;
    std::vector<double> values_;
    std::uint64_t layout_ = 0;
    double time_ = unset;
    bool framed_ = false, bonesPending_ = false;
    std::string bad_;
};

} // namespace

std::unique_ptr<LiveDecoder> makeVmcDecoder() { return std::make_unique<VmcDecoder>(); }

} // namespace chartoon::live
