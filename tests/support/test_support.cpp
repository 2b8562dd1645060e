#include "test_support.hpp"

#include <chartoon/face_io.hpp>
#include <chartoon/plugin_loader.hpp>
#include <chartoon/xml.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace chartoon::test {

std::vector<std::string> linesOf(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

std::filesystem::path writeFormatFile(const std::string& name, const std::string& text) {
    const std::filesystem::path f = outputDir() / "formats" / name;
    std::filesystem::create_directories(f.parent_path());
    writeFile(f, text);
    return f;
}

std::filesystem::path writeFormatLines(const std::string& name, const std::vector<std::string>& lines) {
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    return writeFormatFile(name, text);
}

std::string importError(const std::filesystem::path& p) {
    try {
        (void)plugins().importFile(p);
    } catch (const Error& e) {
        return e.what();
    }
    return "(read without an error)";
}

const Registry& plugins() {
    // Never destroyed: the plugins stay loaded until the process ends. Unloading a library
    // whose own libraries allocated when loaded (FFmpeg's, in the video plugin) would leave
    // those allocations unreachable, and a leak checker would blame the tests for them.
    static const Registry* r = [] {
        auto* reg = new Registry;
        loadPlugins(*reg, defaultPluginDirectories());
        return reg;
    }();
    return *r;
}

Face faceFromText(const std::string& xml, const std::string& name, const std::filesystem::path& base) {
    return readFace(readXmlText(xml, name), plugins(), base);
}

std::string faceXml(const std::string& parameters, const std::string& components) {
    return "<chartoon-face format=\"1\" width=\"200\" height=\"200\">\n<parameters>" + parameters +
           "</parameters>\n<components>\n" + components + "</components>\n</chartoon-face>\n";
}

std::filesystem::path outputDir() {
    std::filesystem::path p(CHARTOON_TEST_OUTPUT_DIR);
    std::filesystem::create_directories(p);
    return p;
}

std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void writeFile(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
}

CommandResult runChartoon(const std::string& args) {
    static int counter = 0;
    auto errFile = outputDir() / ("stderr-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".txt");
    std::string cmd = std::string("'") + CHARTOON_CLI + "' " + args + " 2>'" + errFile.string() + "'";
    CommandResult r;
    FILE* pipe = ::popen(cmd.c_str(), "r");
    if (!pipe) return r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
    int status = ::pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.err = readFile(errFile);
    std::filesystem::remove(errFile);
    return r;
}

bool eventually(const std::function<bool()>& condition) {
    for (int i = 0; i < 500; ++i) {
        if (condition()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return condition();
}

std::size_t residentBytes() {
    std::ifstream in("/proc/self/statm");
    std::size_t pages = 0, resident = 0;
    in >> pages >> resident;
    return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

double cpuSecondsWithoutDescriptors(const std::function<void()>& then) {
    rlimit saved{};
    if (::getrlimit(RLIMIT_NOFILE, &saved) != 0) throw std::runtime_error("getrlimit failed");
    const int lowestFree = ::dup(0);
    if (lowestFree < 0) throw std::runtime_error("no descriptor to begin with");
    ::close(lowestFree);
    rlimit none = saved;
    none.rlim_cur = static_cast<rlim_t>(lowestFree); // no descriptor can be made
    if (::setrlimit(RLIMIT_NOFILE, &none) != 0) throw std::runtime_error("setrlimit failed");
    auto cpu = [] {
        rusage u{};
        ::getrusage(RUSAGE_SELF, &u);
        return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    };
    then();
    const double before = cpu();
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const double spent = cpu() - before;
    ::setrlimit(RLIMIT_NOFILE, &saved);
    return spent;
}

ImageDifference compareImages(const RasterCanvas& a, const RasterCanvas& b, int tolerance,
                              const std::filesystem::path& diffOut) {
    ImageDifference d;
    d.width = a.width();
    d.height = a.height();
    if (a.width() != b.width() || a.height() != b.height()) {
        d.sizeMismatch = true;
        return d;
    }
    RasterCanvas diff(a.width(), a.height());
    diff.clear(Colour{255, 255, 255, 255});
    for (int y = 0; y < a.height(); ++y) {
        const unsigned char* ra = a.data() + static_cast<std::ptrdiff_t>(y) * a.stride();
        const unsigned char* rb = b.data() + static_cast<std::ptrdiff_t>(y) * b.stride();
        unsigned char* rd = diff.data() + static_cast<std::ptrdiff_t>(y) * diff.stride();
        for (int x = 0; x < a.width(); ++x) {
            int worst = 0;
            for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(ra[x * 4 + c] - rb[x * 4 + c]));
            d.largest = std::max(d.largest, worst);
            if (worst > tolerance) {
                ++d.differing;
                rd[x * 4 + 0] = 0; rd[x * 4 + 1] = 0; rd[x * 4 + 2] = 255; rd[x * 4 + 3] = 255; // red (BGRA)
            } else {
                // A faint copy of the expected image, for orientation.
                for (int c = 0; c < 3; ++c) rd[x * 4 + c] = static_cast<unsigned char>(192 + rb[x * 4 + c] / 4);
            }
        }
    }
    if (d.differing > 0 && !diffOut.empty()) {
        diff.markDirty();
        diff.writePng(diffOut);
    }
    return d;
}

} // namespace chartoon::test
