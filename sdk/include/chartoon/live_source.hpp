// Live sources: plugins that turn a network protocol's packets (a tracker's stream, another
// program's values) into named channels, and back, for `chartoon send` (docs/plugins.md,
// "Live sources"; docs/player.md, "Live sources"). The host owns the sockets, the threads and the limits; a plugin only
// decodes and encodes bytes, so every protocol gets the same safety and the same counts.
#pragma once

#include <chartoon/export.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace chartoon {

class Diagnostics;

// One frame of a performer, as a decoder hands it to the host. Everything it points to lives
// until LiveFrameSink::frame() returns.
struct CHARTOON_API LiveFrame {
    // Who the frame is of, when a stream carries several performers (OpenSeeFace's face id,
    // Live Link Face's subject name); empty when the protocol has one.
    std::string_view subject;
    // The channel names; the same object, unchanged, for as long as `layout` is.
    const std::vector<std::string>* channels = nullptr;
    // Changes whenever `channels` changes (a new header, a blendshape seen for the first
    // time), so the host binds its maps again only then.
    std::uint64_t layout = 0;
    // One value per channel. NaN: this frame does not say (the host keeps the last value).
    std::span<const double> values;
    // The sender's time of the frame in seconds, NaN when the protocol has none.
    double time = 0;
};

class CHARTOON_API LiveFrameSink {
public:
    virtual void frame(const LiveFrame& frame) = 0;

protected:
    ~LiveFrameSink() = default;
};

// What became of one packet.
enum class LiveDecode {
    Frames,    // whole frames went to the sink (one or more)
    Consumed,  // read, but no frame yet (a header, VMC values before their Apply)
    Malformed, // not this protocol, or values that cannot be (the host counts and drops it)
    Truncated, // shorter than its own layout says
};

// Reads one connection's packets, in arrival order, on the source's thread. Not shared
// between threads; may keep state between packets (a header, pending values).
class CHARTOON_API LiveDecoder {
public:
    virtual ~LiveDecoder() = default;
    // One datagram, or one line of a stream for a line protocol. Must not throw (the host
    // counts a throw as malformed). When it returns Malformed or Truncated, `problem` (when
    // given) says what was wrong, for the host's log of the first few.
    virtual LiveDecode decode(std::span<const unsigned char> packet, LiveFrameSink& sink, std::string* problem) = 0;
};

// Writes frames of a file's channels as packets, for `chartoon send`.
class CHARTOON_API LiveEncoder {
public:
    virtual ~LiveEncoder() = default;
    // The packets of one frame (values in the channel order given at creation), sent in the
    // order given: a datagram each over UDP, one after the other over a stream. The vector is
    // the caller's, reused between frames.
    virtual void encode(double time, std::span<const double> values, std::vector<std::vector<unsigned char>>& packets) = 0;
};

// Starts with its size as the plugin was compiled, like ComponentType (docs/plugins.md).
struct CHARTOON_API LiveSourceType {
    std::uint32_t structSize = sizeof(LiveSourceType);
    std::shared_ptr<const void> library; // before the functions: destroyed after them
    std::string pluginId;
    std::string id;          // e.g. "live.ascii"
    std::string protocol;    // what users type: --protocol ascii, protocol="livelink" in a scene
    std::string displayName; // e.g. "Live Link Face (iPhone)"
    std::vector<std::string> transports; // "udp", "tcp"
    int defaultPort = 0;
    // Over a stream, the host splits the bytes at '\n' and decodes each line; else the
    // protocol is datagrams only.
    bool lines = false;
    std::function<std::unique_ptr<LiveDecoder>()> createDecoder;
    // An encoder of these channels; channels the protocol cannot carry are named in
    // `warnings` and left out; throws chartoon::Error when it can carry none of them.
    std::function<std::unique_ptr<LiveEncoder>(const std::vector<std::string>& channels, Diagnostics* warnings)> createEncoder;
};

} // namespace chartoon
