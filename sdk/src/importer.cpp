#include <chartoon/error.hpp>
#include <chartoon/input_file.hpp>
#include <chartoon/registry.hpp>

#include <chartoon/xml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

namespace chartoon {

std::vector<std::string> ImportedData::channelNames() const {
    if (frames) return frames->columns;
    std::vector<std::string> names;
    for (const auto& c : animation.channels) names.push_back(c.parameter);
    return names;
}

Animation ImportedData::toAnimation() const { return frames ? movieToAnimation(*frames) : animation; }

void Registry::addImporter(ImporterType importer) {
    if (importer.structSize < sizeof(ImporterType))
        throw Error("importer '" + importer.id + "' was registered with a " + std::to_string(importer.structSize) +
                    "-byte importer struct; this host reads " + std::to_string(sizeof(ImporterType)) + " bytes (rebuild the plugin against this SDK)");
    importer.structSize = sizeof(ImporterType);
    if (importer.id.empty()) throw Error("an importer needs an id");
    if (!importer.read) throw Error("importer '" + importer.id + "' has no read function");
    if (importer.extensions.empty()) throw Error("importer '" + importer.id + "' names no file extension");
    for (auto& e : importer.extensions) {
        if (e.size() < 2 || e[0] != '.') throw Error("importer '" + importer.id + "': an extension is written with its dot, like .csv, not '" + e + "'");
        std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    }
    if (importers_.count(importer.id)) throw Error("importer '" + importer.id + "' is already registered");
    if (importer.displayName.empty()) importer.displayName = importer.id;
    std::string id = importer.id;
    importers_.emplace(std::move(id), std::make_shared<ImporterType>(std::move(importer)));
}

const ImporterType* Registry::importerType(std::string_view id) const {
    auto it = importers_.find(id);
    return it == importers_.end() ? nullptr : it->second.get();
}

std::vector<const ImporterType*> Registry::importerTypes() const {
    std::vector<const ImporterType*> out;
    for (const auto& [id, t] : importers_) out.push_back(t.get());
    return out;
}

namespace {

std::string headOf(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
    return head;
}

bool sniffs(const ImporterType& t, const std::filesystem::path& file, std::string_view head) {
    try {
        return t.sniff(file, head);
    } catch (...) {
        return false; // a sniff that throws says no
    }
}

std::string lowerExtension(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::string number(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "infinity" : "-infinity";
    return formatNumber(v);
}

// What an importer hands back, checked before anything uses it: a NaN would spread to every
// frame posed from it and be written out as files our own readers refuse. Empty when sound.
std::string problemWith(const ImportedData& d) {
    if (d.frames) {
        const MovieScript& m = *d.frames;
        if (!(std::isfinite(m.fps) && m.fps > 0)) return "a frame rate of " + number(m.fps) + " (frames need a positive rate)";
        if (m.rows.empty()) return "no frames";
        for (std::size_t f = 0; f < m.rows.size(); ++f) {
            if (m.rows[f].size() != m.columns.size())
                return "frame " + std::to_string(f) + " has " + std::to_string(m.rows[f].size()) + " values for " + std::to_string(m.columns.size()) + " columns";
            for (std::size_t c = 0; c < m.rows[f].size(); ++c)
                if (!std::isfinite(m.rows[f][c])) return "frame " + std::to_string(f) + " gives " + m.columns[c] + " the value " + number(m.rows[f][c]);
        }
    }
    if (!(std::isfinite(d.rate) && d.rate >= 0)) return "a rate of " + number(d.rate);
    for (const auto& c : d.animation.channels)
        for (std::size_t k = 0; k < c.knots.size(); ++k) {
            const Knot& x = c.knots[k];
            if (!std::isfinite(x.time) || x.time < 0) return "channel " + c.parameter + " has a knot at " + number(x.time) + " s";
            if (!std::isfinite(x.value)) return "channel " + c.parameter + " has the value " + number(x.value) + " at " + number(x.time) + " s";
            if (k > 0 && x.time < c.knots[k - 1].time)
                return "channel " + c.parameter + "'s knots are out of order (" + number(x.time) + " s after " + number(c.knots[k - 1].time) + " s)";
        }
    for (const auto& t : d.labels)
        for (const auto& l : t.labels)
            if (!std::isfinite(l.start) || !std::isfinite(l.end) || l.start < 0 || l.end < l.start)
                return "label track " + t.name + " has a label '" + l.text + "' from " + number(l.start) + " to " + number(l.end) + " s";
    return {};
}

} // namespace

// The choice of importerFor(); `recognised` says whether a sniff (or the absence of one)
// chose it, rather than the extension alone.
const ImporterType* Registry::chooseImporter(const std::filesystem::path& file, bool& recognised) const {
    const std::string ext = lowerExtension(file);
    std::error_code ec;
    const std::string head = std::filesystem::is_regular_file(file, ec) ? headOf(file) : std::string();
    recognised = true;
    const ImporterType* byName = nullptr;
    for (const auto& [id, t] : importers_) {
        if (std::find(t->extensions.begin(), t->extensions.end(), ext) == t->extensions.end()) continue;
        if (!t->sniff || sniffs(*t, file, head)) return t.get();
        if (!byName) byName = t.get();
    }
    // Another format's, renamed: known by its content.
    if (!head.empty())
        for (const auto& [id, t] : importers_)
            if (t->sniff && sniffs(*t, file, head)) return t.get();
    // Named like one but not recognised: that importer says what is wrong with it.
    recognised = false;
    return byName;
}

const ImporterType* Registry::importerFor(const std::filesystem::path& file) const {
    bool recognised = false;
    return chooseImporter(file, recognised);
}

ImportedData Registry::importFile(const std::filesystem::path& file, Diagnostics* warnings) const {
    checkInputFile(file, limits::movieBytes, "file of values over time");
    bool recognised = false;
    const ImporterType* t = chooseImporter(file, recognised);
    if (!t) {
        std::vector<std::string> exts;
        for (const auto& [id, imp] : importers_)
            for (const auto& e : imp->extensions)
                if (std::find(exts.begin(), exts.end(), e) == exts.end()) exts.push_back(e);
        std::sort(exts.begin(), exts.end());
        std::string known;
        for (const auto& e : exts) known += (known.empty() ? "" : ", ") + e;
        throw Error("no importer reads this file (`chartoon formats` lists them: " + (known.empty() ? std::string("none loaded") : known) + ")",
                    file.string());
    }
    // Chosen by its extension alone (no sniff recognised the file): say which formats were
    // tried, with the reader's own reason.
    std::string others;
    if (!recognised) {
        const std::string ext = lowerExtension(file);
        for (const auto& [id, imp] : importers_)
            if (std::find(imp->extensions.begin(), imp->extensions.end(), ext) != imp->extensions.end())
                others += (others.empty() ? "" : ", ") + imp->displayName;
    }
    ImportedData read;
    try {
        read = t->read(file, warnings);
    } catch (const Error& e) {
        // One format of that extension: its reader's reason says it all.
        if (others.find(", ") == std::string::npos) throw;
        throw Error("not a file of any format read as " + file.extension().string() + " (" + others + "); as a " + t->displayName + ": " +
                        e.message(),
                    e.file(), e.line());
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        throw Error("importer '" + t->id + "' (plugin '" + t->pluginId + "') failed: " + e.what(), file.string());
    } catch (...) {
        throw Error("importer '" + t->id + "' (plugin '" + t->pluginId + "') failed", file.string());
    }
    if (const std::string why = problemWith(read); !why.empty())
        throw Error("importer '" + t->id + "' (plugin '" + (t->pluginId.empty() ? std::string("built in") : t->pluginId) +
                        "') read it as something nothing can play — " + why + ": refused",
                    file.string());
    return read;
}

} // namespace chartoon
