#include <chartoon/layer.hpp>
#include <chartoon/point.hpp>

namespace chartoon {

std::string Layer::toString() const {
    return (kind == Kind::Background ? "bg" : "fg") + std::to_string(index);
}

std::optional<Layer> Layer::parse(std::string_view s) {
    if (s.size() != 3 || s[2] < '0' || s[2] > '9') return std::nullopt;
    Layer l;
    l.index = s[2] - '0';
    if (s.starts_with("bg")) l.kind = Kind::Background;
    else if (s.starts_with("fg")) l.kind = Kind::Foreground;
    else return std::nullopt;
    return l;
}

std::string_view toString(PointKind k) {
    switch (k) {
    case PointKind::Master: return "master";
    case PointKind::Slave: return "slave";
    case PointKind::Frozen: return "frozen";
    case PointKind::Fixed: return "fixed";
    }
    return "frozen";
}

std::optional<PointKind> parsePointKind(std::string_view s) {
    if (s == "master") return PointKind::Master;
    if (s == "slave") return PointKind::Slave;
    if (s == "frozen") return PointKind::Frozen;
    if (s == "fixed") return PointKind::Fixed;
    return std::nullopt;
}

} // namespace chartoon
