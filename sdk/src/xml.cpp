#include <chartoon/input_file.hpp>
#include <chartoon/output_file.hpp>
#include <chartoon/xml.hpp>

#include "number_chars.hpp"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <charconv>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

namespace chartoon {
namespace pt = boost::property_tree;

namespace {

// PropertyTree forgets where elements were. Before parsing, every start tag gets an extra
// attribute holding its line, which the conversion below takes back out.
constexpr const char* lineAttribute = "chartoon-source-line";

// Also refuses documents nested deeper than limits::xmlDepth before PropertyTree's recursive
// parser sees them: a hostile file of 100,000 nested elements would overflow its stack.
std::string annotateLines(const std::string& in, const std::string& fileName) {
    std::string out;
    out.reserve(in.size() + in.size() / 8);
    int line = 1, depth = 0;
    const std::size_t n = in.size();
    // The end marker is looked for after the opening one, so that "<!-->" or "<?>" does not
    // end itself where the parser would read on.
    auto copyUntil = [&](std::size_t& i, std::string_view end, std::size_t opening) {
        std::size_t j = in.find(end, i + opening);
        std::size_t stop = j == std::string::npos ? n : j + end.size();
        for (; i < stop; ++i) {
            if (in[i] == '\n') ++line;
            out += in[i];
        }
    };
    for (std::size_t i = 0; i < n;) {
        char ch = in[i];
        if (ch != '<') {
            if (ch == '\n') ++line;
            out += ch;
            ++i;
            continue;
        }
        std::string_view rest(in.data() + i, n - i);
        if (rest.starts_with("<!--")) { copyUntil(i, "-->", 4); continue; }
        if (rest.starts_with("<![CDATA[")) { copyUntil(i, "]]>", 9); continue; }
        if (rest.starts_with("<?")) { copyUntil(i, "?>", 2); continue; }
        if (rest.starts_with("</")) {
            // More end tags than start tags is malformed; the parser says so. Never let them
            // lower the count below what is open, or deeper nesting would go unseen.
            depth = std::max(0, depth - 1);
            copyUntil(i, ">", 2);
            continue;
        }
        if (rest.starts_with("<!"))
            throw Error("<!DOCTYPE> and other declarations are not allowed in CharToon files", fileName, line);
        if (++depth > limits::xmlDepth)
            throw Error("elements are nested more than " + std::to_string(limits::xmlDepth) + " deep; this is not a CharToon file",
                        fileName, line);
        // A start tag: copy the name, add the line, then copy to the end of the tag while
        // respecting quoted attribute values.
        out += '<';
        ++i;
        while (i < n && !std::isspace(static_cast<unsigned char>(in[i])) && in[i] != '>' && in[i] != '/')
            out += in[i++];
        out += " ";
        out += lineAttribute;
        out += "=\"" + std::to_string(line) + "\"";
        char quote = 0;
        for (; i < n; ++i) {
            char c = in[i];
            if (c == '\n') ++line;
            out += c;
            if (quote) {
                if (c == quote) quote = 0;
            } else if (c == '"' || c == '\'') {
                quote = c;
            } else if (c == '>') {
                if (in[i - 1] == '/') --depth; // <empty/> closes itself
                ++i;
                break;
            }
        }
    }
    return out;
}

// A NUL character (&#0;) cannot be written back, so it is not read either.
void rejectNul(const std::string& s, const std::string& fileName, int line) {
    if (s.find('\0') != std::string::npos) throw Error("a NUL character (&#0;) is not allowed", fileName, line);
}

XmlElement fromTree(const std::string& name, const pt::ptree& tree, int parentLine, const std::string& fileName) {
    XmlElement e(name);
    e.line = parentLine;
    e.text = tree.data();
    for (const auto& [key, child] : tree) {
        if (key == "<xmlattr>") {
            for (const auto& [attr, value] : child) {
                if (attr == lineAttribute) {
                    e.line = std::atoi(value.data().c_str());
                } else {
                    rejectNul(value.data(), fileName, e.line);
                    e.attributes.emplace_back(attr, value.data());
                }
            }
        } else if (key == "<xmlcomment>") {
            continue;
        } else {
            e.children.push_back(fromTree(key, child, e.line, fileName));
        }
    }
    rejectNul(e.text, fileName, e.line);
    // Whitespace between child elements is not text.
    if (!e.children.empty()) {
        bool blank = true;
        for (char c : e.text) blank = blank && std::isspace(static_cast<unsigned char>(c));
        if (blank) e.text.clear();
    }
    return e;
}

// Built in place: returning subtrees by value copied each one into its parent, so a deep
// document took time quadratic in its depth (found by the fuzzer: seconds for 1 MiB).
void fillTree(pt::ptree& tree, const XmlElement& e) {
    tree.data() = e.text;
    if (!e.attributes.empty()) {
        pt::ptree& attrs = tree.push_back({"<xmlattr>", pt::ptree()})->second;
        // push_back, not add(): add() reads the name as a path and splits it at dots.
        for (const auto& [k, v] : e.attributes) attrs.push_back({k, pt::ptree(v)});
    }
    for (const auto& c : e.children) fillTree(tree.push_back({c.name, pt::ptree()})->second, c);
}

} // namespace

const std::string* XmlElement::attribute(std::string_view key) const {
    read = true;
    for (std::size_t i = 0; i < attributes.size(); ++i) {
        if (attributes[i].first != key) continue;
        if (attributesRead.size() < attributes.size()) attributesRead.resize(attributes.size(), 0);
        attributesRead[i] = 1;
        return &attributes[i].second;
    }
    return nullptr;
}

namespace {

bool anythingRead(const XmlElement& e) {
    if (e.read) return true;
    for (const auto& c : e.children)
        if (anythingRead(c)) return true;
    return false;
}

} // namespace

void reportUnread(const XmlElement& e, const std::string& file, Diagnostics& out) {
    for (std::size_t i = 0; i < e.attributes.size(); ++i) {
        const std::string& key = e.attributes[i].first;
        if (key == "format") continue; // the root's, read before anything else
        if (i >= e.attributesRead.size() || !e.attributesRead[i])
            out.warn(Error("unknown attribute '" + key + "' on <" + e.name + "> is ignored", file, e.line));
    }
    for (const auto& c : e.children) {
        if (!anythingRead(c)) out.warn(Error("unknown element <" + c.name + "> in <" + e.name + "> is ignored", file, c.line));
        else reportUnread(c, file, out);
    }
}

XmlElement& XmlElement::set(std::string_view key, std::string value) {
    for (auto& [k, v] : attributes) {
        if (k == key) {
            v = std::move(value);
            return *this;
        }
    }
    attributes.emplace_back(std::string(key), std::move(value));
    return *this;
}

XmlElement& XmlElement::set(std::string_view key, double value) { return set(key, formatNumber(value)); }
XmlElement& XmlElement::set(std::string_view key, int value) { return set(key, std::to_string(value)); }
XmlElement& XmlElement::setBool(std::string_view key, bool value) {
    return set(key, std::string(value ? "true" : "false"));
}

XmlElement& XmlElement::add(XmlElement child) {
    children.push_back(std::move(child));
    return *this;
}

XmlElement& XmlElement::addChild(std::string n) {
    children.emplace_back(std::move(n));
    return children.back();
}

std::vector<const XmlElement*> XmlElement::childrenNamed(std::string_view n) const {
    std::vector<const XmlElement*> out;
    for (const auto& c : children)
        if (c.name == n) {
            c.read = true;
            out.push_back(&c);
        }
    return out;
}

const XmlElement* XmlElement::child(std::string_view n) const {
    for (const auto& c : children)
        if (c.name == n) {
            c.read = true;
            return &c;
        }
    return nullptr;
}

XmlDocument readXmlText(const std::string& text, const std::string& fileName) {
    std::istringstream in(annotateLines(text, fileName));
    pt::ptree tree;
    try {
        pt::read_xml(in, tree, pt::xml_parser::no_comments);
    } catch (const pt::xml_parser_error& e) {
        throw Error("not well-formed XML: " + e.message(), fileName, static_cast<int>(e.line()));
    }
    int roots = 0;
    XmlDocument doc;
    doc.file = fileName;
    for (const auto& [key, child] : tree) {
        if (key == "<xmlcomment>") continue;
        if (++roots == 1) doc.root = fromTree(key, child, 1, fileName);
    }
    if (roots == 0) throw Error("no XML element in the file", fileName, 1);
    if (roots > 1) throw Error("more than one top-level XML element", fileName, 1);
    return doc;
}

XmlDocument readXmlFile(const std::filesystem::path& path) {
    return readXmlText(readInputFile(path, limits::documentBytes, "CharToon document"), path.string());
}

std::string writeXmlText(const XmlElement& root) {
    pt::ptree tree;
    fillTree(tree.push_back({root.name, pt::ptree()})->second, root);
    std::ostringstream out;
    pt::write_xml(out, tree, pt::xml_writer_make_settings<std::string>(' ', 2));
    return out.str();
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& bytes) {
    OutputFile file(path);
    // write(2) rather than a stream: its errno says why ("No space left on device"), where a
    // stream's failure says nothing.
    const int fd = ::open(file.path().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0)
        throw Error((file.direct() ? "cannot write to it: " : "cannot write a temporary file beside it: ") + std::string(std::strerror(errno)), path.string());
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const std::string why = n < 0 ? std::strerror(errno) : "nothing could be written";
            ::close(fd);
            throw Error("writing failed: " + why, path.string());
        }
        done += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0 && !file.direct()) throw Error(std::string("writing failed: ") + std::strerror(errno), path.string());
    file.commit();
}

void writeXmlFile(const std::filesystem::path& path, const XmlElement& root) {
    writeFileAtomically(path, writeXmlText(root));
}

Error XmlReader::error(const XmlElement& e, const std::string& message) const {
    return Error(message, file_, e.line);
}

void XmlReader::fail(const XmlElement& e, const std::string& message) const { throw error(e, message); }

void XmlReader::expectRoot(const XmlElement& root, std::string_view name, int supported, std::string_view what) const {
    if (root.name != name)
        fail(root, "not a CharToon " + std::string(what) + ": expected <" + std::string(name) + ">, found <" + root.name + ">");
    const std::string* f = root.attribute("format");
    if (!f) fail(root, "<" + root.name + "> has no format version (format=\"" + std::to_string(supported) + "\")");
    int v = integer(root, "format", 0);
    if (v < 1) fail(root, "format version '" + *f + "' is not valid");
    if (v > supported)
        fail(root, "format version " + *f + " is newer than this CharToon reads (" + std::to_string(supported) + "); update CharToon");
}

void XmlReader::rejectOtherChildren(const XmlElement& e, std::initializer_list<std::string_view> allowed,
                                    std::string_view where) const {
    for (const auto& c : e.children) {
        bool ok = false;
        for (auto a : allowed) ok = ok || c.name == a;
        if (!ok) c.markRead(); // reported here as an error, so not again as a warning
        if (!ok) fail(c, "unknown element <" + c.name + "> in " + (where.empty() ? "<" + e.name + ">" : std::string(where)));
    }
}

void XmlReader::expectName(const XmlElement& e, std::string_view name) const {
    if (e.name != name) fail(e, "expected <" + std::string(name) + ">, found <" + e.name + ">");
}

const std::string& XmlReader::requireString(const XmlElement& e, std::string_view key) const {
    const std::string* v = e.attribute(key);
    if (!v) fail(e, "<" + e.name + "> needs the attribute '" + std::string(key) + "'");
    return *v;
}

std::string XmlReader::string(const XmlElement& e, std::string_view key, std::string fallback) const {
    const std::string* v = e.attribute(key);
    return v ? *v : fallback;
}

std::optional<double> XmlReader::optionalNumber(const XmlElement& e, std::string_view key) const {
    const std::string* v = e.attribute(key);
    if (!v) return std::nullopt;
    auto d = parseNumber(*v);
    if (!d)
        fail(e, "<" + e.name + "> attribute '" + std::string(key) + "' must be a number, not '" + *v + "'");
    return d;
}

double XmlReader::requireNumber(const XmlElement& e, std::string_view key) const {
    requireString(e, key);
    return *optionalNumber(e, key);
}

double XmlReader::number(const XmlElement& e, std::string_view key, double fallback) const {
    return optionalNumber(e, key).value_or(fallback);
}

int XmlReader::integer(const XmlElement& e, std::string_view key, int fallback) const {
    const std::string* v = e.attribute(key);
    if (!v) return fallback;
    int out = 0;
    auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
    if (ec != std::errc() || p != v->data() + v->size())
        fail(e, "<" + e.name + "> attribute '" + std::string(key) + "' must be a whole number, not '" + *v + "'");
    return out;
}

int XmlReader::requireInteger(const XmlElement& e, std::string_view key) const {
    requireString(e, key);
    return integer(e, key, 0);
}

bool XmlReader::boolean(const XmlElement& e, std::string_view key, bool fallback) const {
    const std::string* v = e.attribute(key);
    if (!v) return fallback;
    if (*v == "true" || *v == "1" || *v == "yes") return true;
    if (*v == "false" || *v == "0" || *v == "no") return false;
    fail(e, "<" + e.name + "> attribute '" + std::string(key) + "' must be true or false, not '" + *v + "'");
}

std::string formatNumber(double v) {
    if (v == 0) return "0"; // also folds -0
    // The shortest digits that read back the same, as people write numbers (1000000, 0.25),
    // but never hundreds of digits: very large and very small magnitudes are written in
    // scientific form (1.7976931348623157e+308, 1e-07).
    const double a = std::abs(v);
    const bool fixed = std::isfinite(v) && a >= 1e-6 && a < 1e16;
    return detail::shortestDigits(v, fixed);
}

std::optional<double> parseNumber(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return std::nullopt;
    double d = 0;
    if (!detail::readDouble(s, d) || !std::isfinite(d)) return std::nullopt;
    return d;
}

std::filesystem::path resolveBeside(const std::string& documentFile, const std::filesystem::path& written) {
    // Normal either way, so that what is written back reads back the same ("/../x" is "/x").
    if (written.is_absolute()) return written.lexically_normal();
    return std::filesystem::absolute(std::filesystem::path(documentFile).parent_path() / written).lexically_normal();
}

std::filesystem::path writtenBeside(const std::filesystem::path& documentFile, const std::filesystem::path& target) {
    const auto folder = std::filesystem::absolute(documentFile).parent_path();
    if (target.is_absolute() && target.root_path() == folder.root_path()) return target.lexically_relative(folder);
    return target;
}

} // namespace chartoon
