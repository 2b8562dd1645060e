#include "cli_support.hpp"

#include <chartoon/face_io.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/plugin_loader.hpp>
#include <chartoon/xml.hpp>

#include <cmath>
#include <iostream>

namespace chartoon::cli {

Registry& registry(bool quiet) {
    static Registry r = [quiet] {
        Registry reg;
        loadPlugins(reg, defaultPluginDirectories());
        if (!quiet)
            for (const auto& rej : reg.rejectedPlugins()) {
                // A refused folder (of CHARTOON_PLUGIN_PATH) is no plugin: said as what it is.
                if (std::filesystem::path(rej.file).extension() != ".so")
                    std::cerr << "chartoon: warning: plugin folder " << rej.file << " was not read: " << rej.reason << "\n";
                else std::cerr << "chartoon: warning: plugin " << rej.file << " was not loaded: " << rej.reason << "\n";
            }
        return reg;
    }();
    return r;
}

void applyAssignments(const Face& face, ParameterValues& values, const std::vector<std::string>& sets) {
    for (const auto& s : sets) {
        auto eq = s.find('=');
        if (eq == std::string::npos || eq == 0)
            throw UserError("--set takes ID=VALUE, not '" + s + "'");
        std::string id = s.substr(0, eq);
        auto v = parseNumber(std::string_view(s).substr(eq + 1));
        if (!v) throw UserError("--set " + id + ": '" + s.substr(eq + 1) + "' is not a number");
        const Parameter* p = face.profile.find(id);
        if (!p) throw UserError("--set: the face has no parameter '" + id + "' (`chartoon profile FACE` lists them)");
        if (*v < p->min || *v > p->max)
            std::cerr << "chartoon: warning: " << id << "=" << formatNumber(*v) << " is outside [" << formatNumber(p->min)
                      << ", " << formatNumber(p->max) << "]; clamped to " << formatNumber(p->clamp(*v)) << "\n";
        values.set(id, *v);
    }
}

std::pair<int, int> parseSize(const std::string& text, const std::string& option, int least, int most) {
    auto x = text.find_first_of("xX");
    auto w = x == std::string::npos ? std::nullopt : parseNumber(std::string_view(text).substr(0, x));
    auto h = x == std::string::npos ? std::nullopt : parseNumber(std::string_view(text).substr(x + 1));
    if (!w || !h || *w < least || *h < least || *w > most || *h > most || *w != static_cast<int>(*w) || *h != static_cast<int>(*h))
        throw UserError(option + " takes WIDTHxHEIGHT in whole pixels from " + std::to_string(least) + " to " + std::to_string(most) + ", like 640x480, not '" + text + "'");
    return {static_cast<int>(*w), static_cast<int>(*h)};
}

std::optional<Colour> parseBackground(const std::string& text) {
    auto c = Colour::parse(text);
    if (!c) throw UserError("--background takes a colour like #ffffff, or none, not '" + text + "'");
    if (c->transparent()) return std::nullopt;
    return c;
}

Profile loadProfileOf(const std::string& file) {
    const std::string ext = std::filesystem::path(file).extension().string();
    if (ext == ".ctprofile") return loadProfile(file);
    if (ext == ".ctface") return loadFaceWarning(file).profile;
    throw UserError("the face is a .ctface or a .ctprofile, not '" + file + "'");
}

void addSetOption(CLI::App& cmd, std::vector<std::string>& sets) {
    cmd.add_option("--set", sets, "Set a parameter, ID=VALUE (repeatable); others stay at their neutral")
        ->type_name("ID=VALUE")
        ->allow_extra_args(false);
}

void checkFrameRateOption(double fps) {
    if (!std::isfinite(fps) || !(fps >= limits::minFrameRate) || fps > limits::frameRate)
        throw UserError("--fps must be from " + formatNumber(limits::minFrameRate) + " to " + formatNumber(limits::frameRate));
}

Face loadFaceWarning(const std::filesystem::path& file) {
    Diagnostics warnings;
    Face face = loadFace(file, registry(), &warnings);
    for (const auto& w : warnings.warnings()) {
        const std::string where = w.file().empty() ? file.string() : w.file() + (w.line() ? ":" + std::to_string(w.line()) : "");
        std::cerr << where << ": warning: " << w.message() << "\n";
    }
    return face;
}

std::string soundNamedBy(const std::filesystem::path& animation) {
    try {
        const auto doc = readXmlFile(animation);
        if (const XmlElement* audio = doc.root.child("audio")) return animation.string() + ":" + std::to_string(audio->line);
    } catch (const Error&) {
    }
    return animation.string();
}

} // namespace chartoon::cli
