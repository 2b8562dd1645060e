// Writing a file the user names without ever leaving it half-written or losing what they
// had: the bytes go to a temporary file beside the target, which then takes the target's
// place with the target's mode and owner (docs/architecture.md, "Files": saving).
//
// - A symlink is written through: its target is replaced, the link stays.
// - A file with other hard links is rewritten in place once the temporary is complete, so
//   that every name still shows the new content.
// - A read-only file is refused with a message; so is a folder.
// - A device, FIFO or socket (/dev/null, /dev/stdout) is written directly.
// - Temporary files are removed on every failure, on SIGINT/SIGTERM/SIGHUP once
//   installSignalCleanup() ran, and, when left by a run that was killed, by the next one.
#pragma once

#include <chartoon/export.hpp>

#include <filesystem>
#include <string>

namespace chartoon {

class CHARTOON_API OutputFile {
public:
    // Throws chartoon::Error naming the file when it cannot be written (read-only, a folder,
    // no such folder). `suffix` ends the temporary's name (".mp4": for writers that choose a
    // format by extension).
    explicit OutputFile(const std::filesystem::path& target, const std::string& suffix = {});
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;
    // Removes the temporary unless committed.
    ~OutputFile();

    // Where to write: the temporary, or the target itself when it is a device or FIFO.
    const std::filesystem::path& path() const noexcept { return writePath_; }
    const std::filesystem::path& target() const noexcept { return target_; }
    bool direct() const noexcept { return direct_; }
    // Puts what was written at path() in the target's place. Throws chartoon::Error (and
    // removes the temporary) when it cannot.
    void commit();

private:
    std::filesystem::path named_, target_, writePath_;
    bool direct_ = false, committed_ = false, keepMode_ = false, inPlace_ = false;
    unsigned mode_ = 0;
    unsigned uid_ = 0, gid_ = 0;
    int slot_ = -1;
};

// Removes the temporaries of an earlier run of CharToon that was killed while writing
// `target` (their writer's process no longer exists).
CHARTOON_API void removeStaleTemporaries(const std::filesystem::path& target);

// Installs SIGINT, SIGTERM and SIGHUP handlers that remove every live temporary file and
// then let the signal end the process as it would have. For programs, not plugins.
CHARTOON_API void installSignalCleanup();

} // namespace chartoon
