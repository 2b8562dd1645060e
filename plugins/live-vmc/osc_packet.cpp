#include "osc_packet.hpp"

#include <cstring>
#include <memory>
#include <vector>

namespace chartoon::live {
namespace {

// What liblo's reader says when it refuses a message (its error numbers, lo_errors.h, as
// lo_message_deserialise gives them), for a sender's developer to read.
std::string loProblem(int code) {
    switch (code) {
    case LO_ESIZE: return "its arguments do not fill the message (bytes left over, or too few for the type tags)";
    case LO_EINVALIDPATH: return "an address not ended by a zero and padded to 4 bytes";
    case LO_ENOTYPE: return "no type tag string after the address";
    case LO_EINVALIDTYPE: return "a type tag string not ended by a zero and padded to 4 bytes";
    case LO_EBADTYPE: return "a type tag string that does not start with ','";
    case LO_EINVALIDARG: return "an argument that does not fit the message or is of no OSC type";
    case LO_EALLOC: return "out of memory";
    default: return "error " + std::to_string(code);
    }
}

constexpr int maxDepth = 8;

std::uint32_t bigEndian32(const unsigned char* p) {
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
}

bool walk(std::span<const unsigned char> bytes, int depth, const std::function<void(const char*, lo_message)>& message,
          std::string& problem, std::vector<unsigned char>& scratch) {
    static constexpr unsigned char bundleTag[8] = {'#', 'b', 'u', 'n', 'd', 'l', 'e', 0};
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), bundleTag, 8) == 0) {
        if (depth >= maxDepth) return problem = "OSC bundles nested deeper than 8", false;
        if (bytes.size() < 16) return problem = "an OSC bundle shorter than its time tag", false;
        std::size_t at = 16; // the tag and the time tag
        while (at < bytes.size()) {
            if (bytes.size() - at < 4) return problem = "an OSC bundle element cut short in its size", false;
            const std::uint32_t size = bigEndian32(bytes.data() + at);
            at += 4;
            if (size == 0 || size % 4 != 0 || size > bytes.size() - at)
                return problem = "an OSC bundle element of a size that does not fit the packet", false;
            if (!walk(bytes.subspan(at, size), depth + 1, message, problem, scratch)) return false;
            at += size;
        }
        return true;
    }
    if (bytes.empty() || bytes[0] != '/') return problem = "not an OSC message or bundle", false;
    // liblo's reader wants writable memory; it copies what it keeps.
    scratch.assign(bytes.begin(), bytes.end());
    int result = 0;
    std::unique_ptr<std::remove_pointer_t<lo_message>, void (*)(lo_message)> m(
        lo_message_deserialise(scratch.data(), scratch.size(), &result), lo_message_free);
    if (!m) return problem = "an OSC message liblo cannot read: " + loProblem(result), false;
    // The path is the first string of the message, checked by liblo to end inside it.
    message(reinterpret_cast<const char*>(scratch.data()), m.get());
    return true;
}

} // namespace

bool forEachOscMessage(std::span<const unsigned char> packet, const std::function<void(const char*, lo_message)>& message,
                       std::string& problem) {
    thread_local std::vector<unsigned char> scratch;
    return walk(packet, 0, message, problem, scratch);
}

} // namespace chartoon::live
