// A small XML document model read and written through Boost.PropertyTree, in which every
// element remembers the line it started on, so that readers can say "file:line: message".
#pragma once

#include <chartoon/error.hpp>
#include <chartoon/export.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace chartoon {

struct CHARTOON_API XmlElement {
    std::string name;
    int line = 0; // 1-based line of the start tag; 0 for elements built in memory
    std::vector<std::pair<std::string, std::string>> attributes; // in file order
    std::vector<XmlElement> children;
    std::string text;
    // What readers looked at (attribute(), child(), childrenNamed(), markRead()), so that
    // what no reader knows can be reported; not part of the document.
    mutable bool read = false;
    mutable std::vector<char> attributesRead;

    XmlElement() = default;
    explicit XmlElement(std::string n) : name(std::move(n)) {}

    const std::string* attribute(std::string_view key) const;
    bool has(std::string_view key) const { return attribute(key) != nullptr; }
    // Sets or replaces an attribute, keeping the order of first assignment.
    XmlElement& set(std::string_view key, std::string value);
    XmlElement& set(std::string_view key, double value);
    XmlElement& set(std::string_view key, int value);
    XmlElement& setBool(std::string_view key, bool value);
    XmlElement& add(XmlElement child);
    XmlElement& addChild(std::string name); // returns the new child
    std::vector<const XmlElement*> childrenNamed(std::string_view n) const;
    const XmlElement* child(std::string_view n) const;
    // For readers that recognise an element by its name alone (it may have no attributes).
    void markRead() const { read = true; }
};

// Warns (file:line) about every attribute and element under `root` that no reader looked at:
// a misspelt attribute (tipz="5") is otherwise silently ignored.
CHARTOON_API void reportUnread(const XmlElement& root, const std::string& file, Diagnostics& out);

struct CHARTOON_API XmlDocument {
    std::string file; // as given, for messages
    XmlElement root;
};

// Parses a file or text; a malformed document throws Error with the file and line.
CHARTOON_API XmlDocument readXmlFile(const std::filesystem::path& path);
CHARTOON_API XmlDocument readXmlText(const std::string& text, const std::string& fileName);
CHARTOON_API std::string writeXmlText(const XmlElement& root);
// Writes to a temporary file beside the target and renames it over the target, so a
// failed save never leaves a half-written file.
CHARTOON_API void writeXmlFile(const std::filesystem::path& path, const XmlElement& root);
// A file a document names (a sound, an expression): as written, relative to the document's
// folder unless absolute; returned absolute.
CHARTOON_API std::filesystem::path resolveBeside(const std::string& documentFile, const std::filesystem::path& written);
// How a document saved as `documentFile` names `target`: relative to its folder when they
// share a root, else absolute.
CHARTOON_API std::filesystem::path writtenBeside(const std::filesystem::path& documentFile, const std::filesystem::path& target);
CHARTOON_API void writeFileAtomically(const std::filesystem::path& path, const std::string& bytes);

// Typed access to attributes, failing with the element's file and line.
class CHARTOON_API XmlReader {
public:
    explicit XmlReader(std::string file) : file_(std::move(file)) {}
    const std::string& file() const noexcept { return file_; }

    [[noreturn]] void fail(const XmlElement& e, const std::string& message) const;
    Error error(const XmlElement& e, const std::string& message) const;

    const std::string& requireString(const XmlElement& e, std::string_view key) const;
    std::string string(const XmlElement& e, std::string_view key, std::string fallback = {}) const;
    double requireNumber(const XmlElement& e, std::string_view key) const;
    double number(const XmlElement& e, std::string_view key, double fallback) const;
    std::optional<double> optionalNumber(const XmlElement& e, std::string_view key) const;
    int integer(const XmlElement& e, std::string_view key, int fallback) const;
    int requireInteger(const XmlElement& e, std::string_view key) const;
    bool boolean(const XmlElement& e, std::string_view key, bool fallback) const;
    // The element must be named `name`.
    void expectName(const XmlElement& e, std::string_view name) const;
    // A document's root: the right element, with a format version this build reads.
    // `what` names the kind of file for messages ("face", "part", "animation").
    void expectRoot(const XmlElement& root, std::string_view name, int supportedFormat, std::string_view what) const;
    // Fails on the first child element not in `allowed` ("unknown element <x> in <parent>").
    void rejectOtherChildren(const XmlElement& e, std::initializer_list<std::string_view> allowed,
                             std::string_view where = {}) const;

private:
    std::string file_;
};

// Numbers written so that reading them back gives the same double (shortest form).
CHARTOON_API std::string formatNumber(double v);
CHARTOON_API std::optional<double> parseNumber(std::string_view s);

} // namespace chartoon
