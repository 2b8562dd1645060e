#include "canvas_overlay.hpp"

#include <chartoon/face.hpp>

#include <cmath>

namespace chartoon::studio {

namespace {

void colour(cairo_t* cr, double r, double g, double b, double a = 1) { cairo_set_source_rgba(cr, r, g, b, a); }

const PosedComponent* posedOf(const Pose& p, const std::string& id) { return p.find(id); }

} // namespace

std::vector<RangeHandle> rangeHandles(StudioState& state, const std::string& id) {
    std::vector<RangeHandle> out;
    const Component* c = state.document().face().find(id);
    const PosedComponent* pc = posedOf(state.pose(), id);
    if (!c || !pc) return out;
    for (std::size_t i = 0; i < c->points.size(); ++i) {
        const ControlPoint& p = c->points[i];
        if (p.kind != PointKind::Master) continue;
        // Handles sit at the range ends, through the same transform as the point.
        auto place = [&](Point local) { return pc->transform.apply(local); };
        if (p.x.active()) {
            out.push_back({{id, i}, 'x', false, place({p.x.atMin, p.rest.y})});
            out.push_back({{id, i}, 'x', true, place({p.x.atMax, p.rest.y})});
        }
        if (p.y.active()) {
            out.push_back({{id, i}, 'y', false, place({p.rest.x, p.y.atMin})});
            out.push_back({{id, i}, 'y', true, place({p.rest.x, p.y.atMax})});
        }
        if (!p.driven()) {
            // The upper cross is the max, as a new master's range has it (the point rises as its
            // parameter grows).
            out.push_back({{id, i}, 'y', true, place({p.rest.x, p.rest.y - pendingReach}), true});
            out.push_back({{id, i}, 'y', false, place({p.rest.x, p.rest.y + pendingReach}), true});
        }
    }
    return out;
}

Bounds selectionBounds(StudioState& state) {
    const Face& face = state.document().face();
    Bounds b;
    for (const auto& pc : state.pose().components)
        for (int n = pc.node; n >= 0; n = face.nodes()[static_cast<std::size_t>(n)].parent)
            if (state.selection().contains(face.nodes()[static_cast<std::size_t>(n)].component->id)) {
                b.include(pc.bounds());
                break;
            }
    return b;
}

void drawOverlay(cairo_t* cr, StudioState& state, const Affine& view, const OverlayOptions& o) {
    const Face& face = state.document().face();
    const Pose& pose = state.pose();
    auto dev = [&](Point p) { return view.apply(p); };
    cairo_save(cr);
    cairo_set_line_width(cr, 1);
    if (o.grid && o.gridStep > 0) {
        colour(cr, 0, 0, 0, 0.08);
        for (double x = 0; x <= face.width; x += o.gridStep) {
            Point a = dev({x, 0}), b = dev({x, face.height});
            cairo_move_to(cr, std::round(a.x) + 0.5, a.y);
            cairo_line_to(cr, std::round(b.x) + 0.5, b.y);
        }
        for (double y = 0; y <= face.height; y += o.gridStep) {
            Point a = dev({0, y}), b = dev({face.width, y});
            cairo_move_to(cr, a.x, std::round(a.y) + 0.5);
            cairo_line_to(cr, b.x, std::round(b.y) + 0.5);
        }
        cairo_stroke(cr);
    }
    // The selection: a dashed box round each selected component (composites: round their parts).
    const double dash[] = {4, 3};
    for (const auto& id : state.selection().ids()) {
        Bounds b;
        for (const auto& pc : pose.components)
            for (int n = pc.node; n >= 0; n = face.nodes()[static_cast<std::size_t>(n)].parent)
                if (face.nodes()[static_cast<std::size_t>(n)].component->id == id) {
                    b.include(pc.bounds());
                    break;
                }
        if (b.empty()) continue;
        Point a = dev({b.minX, b.minY}), c = dev({b.maxX, b.maxY});
        cairo_set_dash(cr, dash, 2, 0);
        colour(cr, 0.1, 0.35, 0.95);
        cairo_rectangle(cr, std::round(a.x) - 3.5, std::round(a.y) - 3.5, std::round(c.x - a.x) + 7, std::round(c.y - a.y) + 7);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
    }
    // Scale handles at the corners of the whole selection (not in Test Mode).
    if (!state.testMode && !state.selection().empty()) {
        Bounds b = selectionBounds(state);
        if (!b.empty())
            for (Point c : {Point{b.minX, b.minY}, Point{b.maxX, b.minY}, Point{b.maxX, b.maxY}, Point{b.minX, b.maxY}}) {
                Point d = dev(c);
                colour(cr, 1, 1, 1);
                cairo_rectangle(cr, std::round(d.x) - 4.5, std::round(d.y) - 4.5, 9, 9);
                cairo_fill_preserve(cr);
                colour(cr, 0.1, 0.35, 0.95);
                cairo_stroke(cr);
            }
    }
    // Points of the selected leaves (or of every part of a selected composite).
    for (const auto& pc : pose.components) {
        bool selected = false;
        for (int n = pc.node; n >= 0 && !selected; n = face.nodes()[static_cast<std::size_t>(n)].parent)
            selected = state.selection().contains(face.nodes()[static_cast<std::size_t>(n)].component->id);
        const bool showAll = state.testMode; // in Test Mode every control point can be grabbed
        const Component& c = *pc.component;
        // A component with a body (a skeleton type) shows its skeleton: its own points, joined.
        if (o.skeletons && (selected || showAll) && !pc.pointSets.empty()) {
            colour(cr, 0.85, 0.45, 0.1, 0.8);
            for (std::size_t i = 0; i < pc.points.size(); ++i) {
                Point p = dev(pc.points[i]);
                if (i == 0) cairo_move_to(cr, p.x, p.y);
                else cairo_line_to(cr, p.x, p.y);
            }
            cairo_stroke(cr);
            // The body's points, to shape it (outside Test Mode).
            if (selected && !state.testMode)
                for (const auto& set : pc.pointSets)
                    for (Point q : set.points) {
                        Point d = dev(q);
                        colour(cr, 0.55, 0.3, 0.7);
                        cairo_arc(cr, d.x, d.y, 3.5, 0, 2 * M_PI);
                        cairo_stroke(cr);
                    }
        }
        if (!o.pointKinds || !(selected || showAll)) continue;
        for (std::size_t i = 0; i < pc.points.size(); ++i) {
            const ControlPoint& p = c.points[i];
            if (showAll && !selected && p.kind != PointKind::Master && p.kind != PointKind::Slave) continue;
            Point d = dev(pc.points[i]);
            const bool current = state.selectedPoint() && *state.selectedPoint() == PointRef{c.id, i};
            switch (p.kind) {
            case PointKind::Master:
                colour(cr, 0.0, 0.65, 0.1);
                cairo_set_line_width(cr, current ? 3 : 2);
                cairo_move_to(cr, d.x - 6, d.y);
                cairo_line_to(cr, d.x + 6, d.y);
                cairo_move_to(cr, d.x, d.y - 6);
                cairo_line_to(cr, d.x, d.y + 6);
                cairo_stroke(cr);
                break;
            case PointKind::Slave:
                colour(cr, 0.1, 0.5, 0.9);
                cairo_rectangle(cr, d.x - 3.5, d.y - 3.5, 7, 7);
                cairo_stroke(cr);
                break;
            case PointKind::Fixed:
                colour(cr, 0.9, 0.5, 0.1);
                cairo_arc(cr, d.x, d.y, 3.5, 0, 2 * M_PI);
                cairo_fill(cr);
                break;
            case PointKind::Frozen:
                colour(cr, 0.35, 0.35, 0.35);
                cairo_arc(cr, d.x, d.y, 3, 0, 2 * M_PI);
                cairo_fill(cr);
                break;
            }
            if (current) {
                colour(cr, 0.1, 0.35, 0.95);
                cairo_set_line_width(cr, 1.5);
                cairo_arc(cr, d.x, d.y, 9, 0, 2 * M_PI);
                cairo_stroke(cr);
            }
            cairo_set_line_width(cr, 1);
        }
        if (o.ranges && selected)
            for (const auto& h : rangeHandles(state, c.id)) {
                Point d = dev(h.where);
                Point from = dev(pc.transform.apply(c.points[h.point.index].rest));
                // Crosses of a master still without a parameter are faint.
                colour(cr, 0.0, 0.65, 0.1, h.pending ? 0.25 : 0.6);
                cairo_move_to(cr, from.x, from.y);
                cairo_line_to(cr, d.x, d.y);
                cairo_stroke(cr);
                // The range ends are small green crosses, turned 45°.
                colour(cr, 0.0, 0.55, 0.1, h.pending ? 0.45 : 1.0);
                cairo_move_to(cr, d.x - 4, d.y - 4);
                cairo_line_to(cr, d.x + 4, d.y + 4);
                cairo_move_to(cr, d.x + 4, d.y - 4);
                cairo_line_to(cr, d.x - 4, d.y + 4);
                cairo_stroke(cr);
                // The selected point's ends say which is which: a range is symmetric as often as
                // not, and which way the max goes is what one sets it for.
                if (state.selectedPoint() && state.selectedPoint()->component == c.id && state.selectedPoint()->index == h.point.index && !h.pending) {
                    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
                    cairo_set_font_size(cr, 10);
                    cairo_move_to(cr, d.x + 7, d.y + 4);
                    cairo_show_text(cr, h.atMax ? "max" : "min");
                }
            }
    }
    cairo_restore(cr);
}

} // namespace chartoon::studio
