// Reading and writing .ctface and .ctprofile files (XML, format="1").
#pragma once

#include <chartoon/export.hpp>
#include <chartoon/face.hpp>
#include <chartoon/xml.hpp>

#include <filesystem>

namespace chartoon {

class Registry;

constexpr int faceFormatVersion = 1;
constexpr int profileFormatVersion = 1;

// Reads and binds a face. Every problem found is reported (Error or ErrorList, each
// "file:line: message"); nothing is returned unless the whole file is good.
CHARTOON_API Face loadFace(const std::filesystem::path& file, const Registry& registry);
CHARTOON_API Face readFace(const XmlDocument& doc, const Registry& registry,
                           const std::filesystem::path& baseDirectory);
CHARTOON_API XmlElement faceToXml(const Face& face, const std::filesystem::path& baseDirectory);
// Atomic: a temporary file renamed over the target.
CHARTOON_API void saveFace(const Face& face, const std::filesystem::path& file);

CHARTOON_API XmlElement profileToXml(const Profile& profile, const std::string& faceName);
CHARTOON_API void saveProfile(const Profile& profile, const std::string& faceName,
                              const std::filesystem::path& file);
CHARTOON_API Profile loadProfile(const std::filesystem::path& file);

// One <component> element (shared by faces, composites and parts).
CHARTOON_API ComponentPtr readComponentXml(const XmlElement& e, const XmlReader& reader, const Registry& registry,
                                           const std::filesystem::path& baseDirectory);
CHARTOON_API XmlElement componentToXml(const Component& c, const std::filesystem::path& baseDirectory);

// Reading parameters (shared by faces, profiles and parts).
CHARTOON_API Parameter readParameter(const XmlElement& e, const XmlReader& reader);
CHARTOON_API XmlElement parameterToXml(const Parameter& p);
// Every <parameter> child of `list` into the profile; each problem (an invalid or repeated
// parameter, another element) goes to `out`, the good ones are kept.
CHARTOON_API void readParameterList(const XmlElement& list, const XmlReader& reader, Profile& profile, Diagnostics& out);

} // namespace chartoon
