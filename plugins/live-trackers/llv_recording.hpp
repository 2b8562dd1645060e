// LLV recordings (.gesichter, think-biq/LLV): Live Link Face datagrams as they arrived, kept
// in a gzip file — a version byte, a big-endian frame count, then each datagram after its
// big-endian size. Read by the same decoder as the live stream, into frames at the stream's
// rate, so a recorded session plays, maps and replays (`chartoon send`) like a take.
#pragma once

#include <chartoon/importer.hpp>

#include <filesystem>
#include <functional>
#include <span>
#include <vector>

namespace chartoon::live {

ImporterType llvRecordingImporter();

// Reads a recording as a stream, handing each datagram to `datagram` in turn: nothing but the
// datagram at hand is held, and the unzipped bytes are counted before any is read, so a gzip
// bomb is refused after 1 GiB of reading, not after 2 GiB of memory. Throws Error naming
// `file` for a file that is not gzip, a container that ends early or says more than it holds,
// or a datagram larger than any Live Link Face packet.
void readLlvDatagrams(const std::filesystem::path& file, const std::function<void(std::span<const unsigned char>)>& datagram);

} // namespace chartoon::live
