// Reading and writing the parts every component has — style, points, drives, behaviours —
// for the SDK's face reader and for component types that hold more point lists.
#pragma once

#include <chartoon/behaviours.hpp>
#include <chartoon/export.hpp>
#include <chartoon/point.hpp>
#include <chartoon/style.hpp>
#include <chartoon/xml.hpp>

#include <vector>

namespace chartoon {

CHARTOON_API Style readStyle(const XmlElement& e, const XmlReader& reader);
CHARTOON_API XmlElement styleToXml(const Style& s);

// <points><point id kind x y label step master><x param at-min at-max/><y …/></point>…
CHARTOON_API std::vector<ControlPoint> readPoints(const XmlElement& pointsElement, const XmlReader& reader);
// The same, reporting every problem to `out`; a point with a problem is kept with what could
// be read of it, so that the rules checked after reading still see every point.
CHARTOON_API std::vector<ControlPoint> readPoints(const XmlElement& pointsElement, const XmlReader& reader, Diagnostics& out);
CHARTOON_API XmlElement pointsToXml(const std::vector<ControlPoint>& pts, const char* name = "points");

CHARTOON_API Behaviours readBehaviours(const XmlElement& e, const XmlReader& reader);
CHARTOON_API XmlElement behavioursToXml(const Behaviours& b);

} // namespace chartoon
