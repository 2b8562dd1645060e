#include <chartoon/error.hpp>

namespace chartoon {
namespace {

std::string describe(const std::string& message, const std::string& file, int line,
                     const std::string& context) {
    std::string s;
    if (!file.empty()) {
        s += file;
        if (line > 0) s += ":" + std::to_string(line);
        s += ": ";
    }
    s += message;
    if (!context.empty()) s += " (" + context + ")";
    return s;
}

std::string joinLines(const std::vector<Error>& errors) {
    std::string s;
    for (const auto& e : errors) {
        if (!s.empty()) s += '\n';
        s += e.what();
    }
    return s;
}

} // namespace

Error::Error(std::string message, std::string file, int line, std::string context)
    : std::runtime_error(describe(message, file, line, context)), message_(std::move(message)),
      file_(std::move(file)), context_(std::move(context)), line_(line) {}

ErrorList::ErrorList(std::vector<Error> errors)
    : Error(joinLines(errors)), errors_(std::move(errors)) {}

void Diagnostics::throwIfAny() const {
    if (errors_.empty()) return;
    if (errors_.size() == 1) throw errors_.front();
    throw ErrorList(errors_);
}

} // namespace chartoon
