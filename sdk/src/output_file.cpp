#include <chartoon/error.hpp>
#include <chartoon/output_file.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <random>

namespace chartoon {
namespace {

namespace fs = std::filesystem;

// The live temporaries, where a signal handler can reach them: fixed slots of plain
// characters, since a handler may not allocate or lock.
constexpr int slotCount = 64;
constexpr std::size_t slotLength = 4096;
std::array<std::atomic<bool>, slotCount> slotUsed{};
std::array<std::array<char, slotLength>, slotCount> slotPath{};

int claimSlot(const fs::path& p) {
    const std::string s = p.string();
    if (s.size() >= slotLength) return -1;
    for (int i = 0; i < slotCount; ++i) {
        bool expected = false;
        if (slotUsed[static_cast<std::size_t>(i)].load()) continue;
        auto& chars = slotPath[static_cast<std::size_t>(i)];
        std::memcpy(chars.data(), s.c_str(), s.size() + 1);
        if (slotUsed[static_cast<std::size_t>(i)].compare_exchange_strong(expected, true)) return i;
    }
    return -1;
}

void releaseSlot(int i) {
    if (i >= 0) slotUsed[static_cast<std::size_t>(i)].store(false);
}

extern "C" void removeTemporariesAndReraise(int sig) {
    for (int i = 0; i < slotCount; ++i)
        if (slotUsed[static_cast<std::size_t>(i)].load()) ::unlink(slotPath[static_cast<std::size_t>(i)].data());
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

// ".NAME.tmp-PID-RANDOM[SUFFIX]": the writer's process id tells a later run whether the
// writer is still at work.
const std::string temporaryMarker = ".tmp-";

fs::path resolveLinks(const fs::path& named) {
    fs::path p = named;
    for (int hops = 0; hops < 40; ++hops) {
        std::error_code ec;
        if (!fs::is_symlink(fs::symlink_status(p, ec))) return p;
        // A link to a pipe, socket or device (/dev/stdout, /proc/self/fd/1 → "pipe:[…]") is
        // written through as it is: its target may be no path at all.
        const fs::file_status through = fs::status(p, ec);
        if (!ec && fs::exists(through) && !fs::is_regular_file(through) && !fs::is_directory(through)) return p;
        fs::path to = fs::read_symlink(p, ec);
        if (ec) throw Error("cannot follow the link: " + ec.message(), named.string());
        p = to.is_absolute() ? to : p.parent_path() / to;
    }
    throw Error("too many levels of links", named.string());
}

} // namespace

void removeStaleTemporaries(const fs::path& target) {
    const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    const std::string prefix = "." + target.filename().string() + temporaryMarker;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.rfind(prefix, 0) != 0) continue;
        const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
        if (pid <= 0) continue;
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue; // still alive (or not ours to judge)
        std::error_code ignored;
        fs::remove(it->path(), ignored);
    }
}

OutputFile::OutputFile(const fs::path& target, const std::string& suffix) : named_(target) {
    target_ = resolveLinks(target);
    std::error_code ec;
    const fs::file_status st = fs::status(target_, ec);
    const fs::path dir = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
    if (fs::exists(st)) {
        if (fs::is_directory(st)) throw Error("is a folder; give a file name", named_.string());
        if (!fs::is_regular_file(st)) {
            // A device, FIFO or socket: written as it is, never replaced.
            direct_ = true;
            writePath_ = target_;
            return;
        }
        struct stat info {};
        if (::stat(target_.c_str(), &info) != 0) throw Error(std::string("cannot read the file's mode: ") + std::strerror(errno), named_.string());
        // The write bits, not access(): root may write anything, but a read-only file says
        // its owner wants it kept.
        if ((info.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0)
            throw Error("is read-only; make it writable or choose another name", named_.string());
        keepMode_ = true;
        mode_ = info.st_mode & 07777;
        uid_ = info.st_uid;
        gid_ = info.st_gid;
        inPlace_ = info.st_nlink > 1;
    } else if (!fs::is_directory(dir, ec)) {
        throw Error("the folder " + dir.string() + " does not exist", named_.string());
    }
    removeStaleTemporaries(target_);
    std::random_device rd;
    writePath_ = dir / ("." + target_.filename().string() + temporaryMarker + std::to_string(::getpid()) + "-" +
                        std::to_string(rd()) + suffix);
    slot_ = claimSlot(writePath_);
}

OutputFile::~OutputFile() {
    if (!committed_ && !direct_) {
        std::error_code ec;
        fs::remove(writePath_, ec);
    }
    releaseSlot(slot_);
}

void OutputFile::commit() {
    if (committed_ || direct_) {
        committed_ = true;
        return;
    }
    auto fail = [&](const std::string& why) {
        std::error_code ec;
        fs::remove(writePath_, ec);
        committed_ = true; // nothing left to remove
        throw Error(why, named_.string());
    };
    if (inPlace_) {
        // Every hard link must see the new content: copy it into the existing file. The
        // temporary is complete, so the space is there; the window is the copy itself.
        std::ifstream in(writePath_, std::ios::binary);
        std::ofstream out(target_, std::ios::binary | std::ios::trunc);
        if (!in || !out) fail("cannot rewrite the file in place");
        out << in.rdbuf();
        out.flush();
        if (!out) fail("rewriting the file failed (disk full?)");
        std::error_code ec;
        fs::remove(writePath_, ec);
        committed_ = true;
        return;
    }
    if (keepMode_) {
        ::chmod(writePath_.c_str(), static_cast<mode_t>(mode_));
        // Only root can give a file away; others keep their own ownership, as an editor would.
        if (::geteuid() == 0) [[maybe_unused]] int ignored = ::chown(writePath_.c_str(), uid_, gid_);
    }
    std::error_code ec;
    fs::rename(writePath_, target_, ec);
    if (ec) fail("cannot replace the file: " + ec.message());
    committed_ = true;
}

void installSignalCleanup() {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction sa {};
        sa.sa_handler = removeTemporariesAndReraise;
        sigemptyset(&sa.sa_mask);
        sa.sa_flags = SA_RESETHAND;
        ::sigaction(sig, &sa, nullptr);
    }
}

} // namespace chartoon
