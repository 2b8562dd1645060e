#include <chartoon/score/score_layout.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace chartoon::score {

namespace {

// A channel the face lacks is drawn over the range its knots span (at least −1…1).
Staff foreignStaff(const Channel& c) {
    Staff s;
    s.parameter = s.label = c.parameter;
    s.group = "not in the face";
    s.inFace = false;
    for (const auto& k : c.knots) {
        s.min = std::min(s.min, k.value);
        s.max = std::max(s.max, k.value);
    }
    return s;
}

} // namespace

ScoreLayout::ScoreLayout(const Animation& animation, const Profile* profile, const std::vector<LabelTrack>& labels,
                         const ScoreView& view, int width, int height, bool hasSound)
    : view_(view), width_(std::max(width, headerWidth + 10)), height_(std::max(height, 1)) {
    overview_ = {headerWidth, 0, width_ - headerWidth, overviewHeight};
    ruler_ = {headerWidth, overviewHeight, width_ - headerWidth, rulerHeight};
    wave_ = {headerWidth, ruler_.bottom(), width_ - headerWidth, hasSound ? waveHeight : 0};
    staves_ = {headerWidth, wave_.bottom(), width_ - headerWidth, std::max(0, height_ - wave_.bottom())};

    duration_ = std::max(1.0, animation.duration());
    for (const auto& t : labels)
        for (const auto& l : t.labels) duration_ = std::max(duration_, l.end);

    // The staves: the face's parameters in its order, grouped by group in order of first
    // appearance; then channels the face has no parameter for.
    std::vector<Staff> all;
    if (profile)
        for (const auto& p : profile->parameters())
            all.push_back({p.id, p.label.empty() ? p.id : p.label, p.group.empty() ? "other" : p.group, p.min, p.neutral, p.max, true, {}});
    for (const auto& c : animation.channels)
        if (!profile || !profile->find(c.parameter)) {
            Staff s = foreignStaff(c);
            if (!profile) s.group = "channels";
            all.push_back(std::move(s));
        }
    std::vector<std::string> order;
    std::map<std::string, std::vector<Staff>> byGroup;
    for (auto& s : all) {
        if (!view_.solo.empty() && s.parameter != view_.solo) continue;
        if (view_.solo.empty() && view_.hiddenStaves.count(s.parameter)) continue;
        if (!byGroup.count(s.group)) order.push_back(s.group);
        byGroup[s.group].push_back(std::move(s));
    }

    const int staffH = std::max(16, static_cast<int>(std::lround(staffHeight * view_.valueZoom)));
    int y = staves_.y - view_.scrollY;
    for (std::size_t t = 0; t < labels.size(); ++t) {
        labelRows_.push_back({t, {headerWidth, y, staves_.width, labelHeight}});
        y += labelHeight;
    }
    for (const auto& g : order) {
        GroupRow row{g, view_.collapsedGroups.count(g) > 0, static_cast<int>(byGroup[g].size()), {0, y, width_, groupHeight}};
        groups_.push_back(row);
        y += groupHeight;
        if (row.collapsed) continue;
        for (auto& s : byGroup[g]) {
            s.area = {headerWidth, y, staves_.width, staffH};
            stafflist_.push_back(std::move(s));
            y += staffH;
        }
    }
    contentHeight_ = y + view_.scrollY - staves_.y;
}

double ScoreLayout::valueAt(const Staff& s, double y) const {
    const double top = s.area.y + 7, bottom = s.area.bottom() - 7;
    if (bottom <= top || s.max <= s.min) return s.neutral;
    return s.max - (y - top) / (bottom - top) * (s.max - s.min);
}

double ScoreLayout::yAt(const Staff& s, double v) const {
    const double top = s.area.y + 7, bottom = s.area.bottom() - 7;
    if (s.max <= s.min) return (top + bottom) / 2;
    return top + (s.max - v) / (s.max - s.min) * (bottom - top);
}

double ScoreLayout::overviewX(double t) const { return overview_.x + t / duration_ * overview_.width; }
double ScoreLayout::overviewTime(double x) const { return (x - overview_.x) / std::max(1, overview_.width) * duration_; }

const Staff* ScoreLayout::staffAt(int x, int y) const {
    if (!staves_.contains(std::max(x, staves_.x), y)) return nullptr;
    for (const auto& s : stafflist_)
        if (y >= s.area.y && y < s.area.bottom() && x >= 0 && x < width_) return &s;
    return nullptr;
}

const Staff* ScoreLayout::staffOf(const std::string& parameter) const {
    for (const auto& s : stafflist_)
        if (s.parameter == parameter) return &s;
    return nullptr;
}

const GroupRow* ScoreLayout::groupAt(int x, int y) const {
    if (!staves_.contains(std::max(x, staves_.x), y)) return nullptr;
    for (const auto& g : groups_)
        if (g.area.contains(x, y)) return &g;
    return nullptr;
}

const LabelRow* ScoreLayout::labelRowAt(int x, int y) const {
    if (!staves_.contains(std::max(x, staves_.x), y)) return nullptr;
    for (const auto& r : labelRows_)
        if (y >= r.area.y && y < r.area.bottom()) return &r;
    return nullptr;
}

std::optional<core::KnotRef> ScoreLayout::knotAt(const Animation& a, int x, int y) const {
    const Staff* s = staffAt(x, y);
    if (!s || x < staves_.x) return std::nullopt;
    const Channel* c = a.find(s->parameter);
    if (!c) return std::nullopt;
    const double slack = knotRadius + 2;
    // Only the knots within reach in time: a channel may hold a knot per frame for an hour.
    const double t0 = timeAt(x - slack), t1 = timeAt(x + slack);
    auto it = std::lower_bound(c->knots.begin(), c->knots.end(), t0, [](const Knot& k, double t) { return k.time < t; });
    std::optional<core::KnotRef> best;
    double bestDistance = slack * slack + 1e-9;
    for (; it != c->knots.end() && it->time <= t1; ++it) {
        const double dx = xAt(it->time) - x, dy = yAt(*s, it->value) - y;
        // The later of two knots at one time wins a tie: it is the one drawn on top.
        if (dx * dx + dy * dy <= bestDistance) {
            bestDistance = dx * dx + dy * dy;
            best = core::KnotRef{s->parameter, static_cast<std::size_t>(it - c->knots.begin())};
        }
    }
    return best;
}

std::optional<core::LabelRef> ScoreLayout::labelAt(const std::vector<LabelTrack>& labels, int x, int y) const {
    const LabelRow* r = labelRowAt(x, y);
    if (!r || x < staves_.x || r->track >= labels.size()) return std::nullopt;
    const auto& t = labels[r->track].labels;
    // The last drawn (latest starting) label under the pointer; a point label is a few pixels wide.
    for (std::size_t i = t.size(); i-- > 0;) {
        const double a = xAt(t[i].start), b = std::max(xAt(t[i].end), a + 6);
        if (x >= a && x <= b) return core::LabelRef{r->track, i};
    }
    return std::nullopt;
}

} // namespace chartoon::score
