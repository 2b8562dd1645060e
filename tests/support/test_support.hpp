// Helpers the suites share: the real plugin registry, faces written inline, running the
// command, and comparing images with a tolerance.
#pragma once

#include <chartoon/cairo_renderer.hpp>
#include <chartoon/face.hpp>
#include <chartoon/registry.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace chartoon::test {

// The first-party plugins from the build tree, loaded once.
const Registry& plugins();

// A face from XML text (inline in a test); `name` is the file name used in messages.
Face faceFromText(const std::string& xml, const std::string& name = "inline.ctface",
                  const std::filesystem::path& base = CHARTOON_SOURCE_DIR);

// Wraps component XML in a face with the given parameters XML.
std::string faceXml(const std::string& parameters, const std::string& components);

std::filesystem::path outputDir(); // created on demand
std::string readFile(const std::filesystem::path& p);
void writeFile(const std::filesystem::path& p, const std::string& text);

// For the importers' tests: a file's lines as they are (a CR stays on its line), and
// broken variants written to outputDir()/formats/NAME, whole or as lines (each + "\n").
std::vector<std::string> linesOf(const std::filesystem::path& p);
std::filesystem::path writeFormatFile(const std::string& name, const std::string& text);
std::filesystem::path writeFormatLines(const std::string& name, const std::vector<std::string>& lines);
// What the registry's importFile says about a file, or "(read without an error)".
std::string importError(const std::filesystem::path& p);

struct CommandResult {
    int status = -1;
    std::string out, err;
};
// Runs the chartoon command with the given arguments (shell-quoted by the caller).
CommandResult runChartoon(const std::string& args);

struct ImageDifference {
    int width = 0, height = 0;
    long differing = 0;  // pixels with any channel beyond the tolerance
    int largest = 0;     // the largest per-channel difference
    bool sizeMismatch = false;
};
// Waits (up to 5 s) for a condition another thread makes true; its last answer.
bool eventually(const std::function<bool()>& condition);

// The process's resident memory, from /proc/self/statm.
std::size_t residentBytes();

// With no file descriptor to be had (RLIMIT_NOFILE at the lowest free one), runs `then`
// (which may use descriptors made before) and waits a second: the CPU seconds the process
// spent in that second. The limit is put back before it returns.
double cpuSecondsWithoutDescriptors(const std::function<void()>& then);

ImageDifference compareImages(const RasterCanvas& a, const RasterCanvas& b, int tolerance,
                              const std::filesystem::path& diffOut);

} // namespace chartoon::test
