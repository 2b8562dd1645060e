// A shared library with no manifest whose constructor would leave a mark: the host must refuse
// it from its file, before loading it runs the constructor.
#include <cstdio>
#include <cstdlib>

namespace {
__attribute__((constructor)) void leaveMark() {
    if (const char* mark = std::getenv("CHARTOON_TEST_CONSTRUCTOR_MARK"))
        if (FILE* f = std::fopen(mark, "w")) std::fclose(f);
}
} // namespace

extern "C" __attribute__((visibility("default"))) int notAPlugin() { return 1; }
