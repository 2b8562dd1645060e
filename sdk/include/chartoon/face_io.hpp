// Reading and writing .ctface and .ctprofile files (XML, format="1").
#pragma once

#include <chartoon/export.hpp>
#include <chartoon/face.hpp>
#include <chartoon/xml.hpp>

#include <filesystem>
#include <set>
#include <string>

namespace chartoon {

class Registry;

constexpr int faceFormatVersion = 1;
constexpr int profileFormatVersion = 1;

// Reads and binds a face. Every problem found is reported (Error or ErrorList, each
// "file:line: message"); nothing is returned unless the whole file is good.
// Warnings (what is probably a mistake but does not stop the face: an unknown attribute, a
// step that does not divide its range) go to `warnings` when given, also when it throws.
CHARTOON_API Face loadFace(const std::filesystem::path& file, const Registry& registry, Diagnostics* warnings = nullptr);
CHARTOON_API Face readFace(const XmlDocument& doc, const Registry& registry,
                           const std::filesystem::path& baseDirectory, Diagnostics* warnings = nullptr);
CHARTOON_API XmlElement faceToXml(const Face& face, const std::filesystem::path& baseDirectory);
// Atomic: a temporary file renamed over the target.
CHARTOON_API void saveFace(const Face& face, const std::filesystem::path& file);

CHARTOON_API XmlElement profileToXml(const Profile& profile, const std::string& faceName);
CHARTOON_API void saveProfile(const Profile& profile, const std::string& faceName,
                              const std::filesystem::path& file);
CHARTOON_API Profile loadProfile(const std::filesystem::path& file, Diagnostics* warnings = nullptr);

// One <component> element (shared by faces, composites and parts).
CHARTOON_API ComponentPtr readComponentXml(const XmlElement& e, const XmlReader& reader, const Registry& registry,
                                           const std::filesystem::path& baseDirectory);
// The same, with problems in its points reported to `out` (the component is still returned).
CHARTOON_API ComponentPtr readComponentXml(const XmlElement& e, const XmlReader& reader, const Registry& registry,
                                           const std::filesystem::path& baseDirectory, Diagnostics& out);
CHARTOON_API XmlElement componentToXml(const Component& c, const std::filesystem::path& baseDirectory);

// Reading parameters (shared by faces, profiles and parts).
CHARTOON_API Parameter readParameter(const XmlElement& e, const XmlReader& reader);
CHARTOON_API XmlElement parameterToXml(const Parameter& p);
// Every <parameter> child of `list` into the profile; each problem (an invalid or repeated
// parameter, another element) goes to `out`, the good ones are kept.
// The ids of parameters that could not be read go to `unreadable` when given.
CHARTOON_API void readParameterList(const XmlElement& list, const XmlReader& reader, Profile& profile, Diagnostics& out,
                                    std::set<std::string>* unreadable = nullptr);
// A warning when the parameter's step does not divide both sides of its range (the ends
// cannot then be reached).
CHARTOON_API void warnAboutStep(const Parameter& p, const std::string& file, Diagnostics& out);

} // namespace chartoon
