#include "face_canvas.hpp"
#include "master_dialog.hpp"

#include <chartoon/cairo_renderer.hpp>
#include <chartoon/core/score_commands.hpp>
#include <chartoon/wx/raster_to_wx.hpp>
#include <chartoon/plugin_call.hpp>
#include <chartoon/xml.hpp>
#include <chartoon/error.hpp>
#include <chartoon/core/commands.hpp>
#include <chartoon/core/test_mode.hpp>
#include <chartoon/face.hpp>
#include <chartoon/registry.hpp>

#include <wx/dcbuffer.h>
#include <wx/menu.h>

#include <cairo.h>

#include <cmath>

namespace chartoon::studio {

FaceCanvas::FaceCanvas(wxWindow* parent, StudioState& state) : wxPanel(parent, wxID_ANY), state_(state) {
    SetBackgroundStyle(wxBG_STYLE_PAINT);
    SetName("face-canvas");
    Bind(wxEVT_PAINT, &FaceCanvas::paint, this);
    for (auto t : {wxEVT_LEFT_DOWN, wxEVT_LEFT_UP, wxEVT_MOTION, wxEVT_LEFT_DCLICK, wxEVT_RIGHT_DOWN, wxEVT_MIDDLE_DOWN,
                   wxEVT_MIDDLE_UP, wxEVT_MOUSEWHEEL})
        Bind(t, &FaceCanvas::mouse, this);
    Bind(wxEVT_KEY_DOWN, &FaceCanvas::key, this);
    Bind(wxEVT_SIZE, [this](wxSizeEvent& e) { Refresh(); e.Skip(); });
    state_.listen([this](int changes) {
        Refresh();
        // New values (a slider, Reset) show at once, not when the event queue empties.
        if (changes & static_cast<int>(Change::Values)) Update();
    });
}

void FaceCanvas::setTool(Tool t) {
    tool_ = t;
    contour_.clear();
    SetCursor(t == Tool::Select ? wxNullCursor : wxCursor(wxCURSOR_CROSS));
    // The status bar says "Drawing" at once, before the first click.
    if (state_.hasDocument()) state_.changed(Change::View);
    Refresh();
}

Affine FaceCanvas::view() const { return viewFor(GetClientSize()); }

Affine FaceCanvas::viewFor(wxSize s) const {
    const Face& f = state_.document().face();
    Affine fit = fitTransform(f.width, f.height, std::max(1, s.x) - 20, std::max(1, s.y) - 20);
    return Affine::translation(10 + pan_.x, 10 + pan_.y) * Affine::scalingAbout({(s.x - 20) / 2.0, (s.y - 20) / 2.0}, zoom_, zoom_) * fit;
}

Point FaceCanvas::toDrawing(wxPoint p) const { return view().inverse().apply({double(p.x), double(p.y)}); }

wxPoint FaceCanvas::toWindow(Point p) const {
    Point d = view().apply(p);
    return {static_cast<int>(std::lround(d.x)), static_cast<int>(std::lround(d.y))};
}

void FaceCanvas::zoomBy(double f) {
    zoom_ = std::clamp(zoom_ * f, 0.1, 20.0);
    Refresh();
}

void FaceCanvas::fit() {
    // The face's canvas and every component wholly off it, wherever it was dragged: a brow
    // left beyond the canvas's edge is found again. One that reaches onto the canvas (a
    // shirt cut by its bottom edge) is seen already and does not shrink the view.
    const Face& f = state_.document().face();
    Bounds all;
    all.include(Point{0, 0});
    all.include(Point{f.width, f.height});
    for (const auto& pc : state_.pose().components) {
        const Bounds b = pc.bounds();
        if (b.empty()) continue;
        const bool onCanvas = b.maxX >= 0 && b.minX <= f.width && b.maxY >= 0 && b.minY <= f.height;
        if (!onCanvas) all.include(b);
    }
    const wxSize s = GetClientSize();
    const double w = std::max(1, s.x - 20), h = std::max(1, s.y - 20);
    const Affine base = fitTransform(f.width, f.height, w, h);
    const Point a = base.apply({all.minX, all.minY}), b = base.apply({all.maxX, all.maxY});
    const bool within = a.x >= -1e-6 && a.y >= -1e-6 && b.x <= w + 1e-6 && b.y <= h + 1e-6;
    // With something beyond the canvas, a little room around it all, so that it does not lie
    // against the window's edge.
    const double room = within ? 1 : 1.06;
    const double spanX = std::max(1e-9, (b.x - a.x) * room), spanY = std::max(1e-9, (b.y - a.y) * room);
    zoom_ = std::clamp(std::min({1.0, w / spanX, h / spanY}), 0.1, 1.0);
    if (within) {
        pan_ = {}; // all on the canvas: the canvas as it fits
    } else {
        // Scaled about the window's middle, the middle of everything comes there.
        const Point mid{(a.x + b.x) / 2, (a.y + b.y) / 2}, centre{w / 2, h / 2};
        pan_ = {-zoom_ * (mid.x - centre.x), -zoom_ * (mid.y - centre.y)};
    }
    Refresh();
}

Point FaceCanvas::snapped(Point p) const {
    if (snap && overlay_.gridStep > 0)
        return {std::round(p.x / overlay_.gridStep) * overlay_.gridStep, std::round(p.y / overlay_.gridStep) * overlay_.gridStep};
    // No more digits than a pixel tells apart: whole units at 1:1, tenths zoomed in beyond 10×,
    // so a dragged point is saved as 200, not 200.0375939849623.
    const Affine v = view();
    const double scale = std::sqrt(std::abs(v.a * v.d - v.b * v.c));
    if (!(scale > 0)) return p;
    return {core::roundToPixel(p.x, 1 / scale), core::roundToPixel(p.y, 1 / scale)};
}

void FaceCanvas::render(wxImage& out, int w, int h, const Affine& v) {
    RasterCanvas canvas(std::max(1, w), std::max(1, h));
    canvas.clear(Colour{0x7d, 0x80, 0x86, 255});
    cairo_t* cr = cairo_create(canvas.surface());
    const Face& face = state_.document().face();
    // The face's canvas, with its background; without one, a checkerboard: it is exported
    // transparent (or over black where a format has no transparency), not white.
    Point a = v.apply({0, 0}), b = v.apply({face.width, face.height});
    if (face.background) {
        const Colour bg = *face.background;
        cairo_rectangle(cr, a.x, a.y, b.x - a.x, b.y - a.y);
        cairo_set_source_rgb(cr, bg.r / 255.0, bg.g / 255.0, bg.b / 255.0);
        cairo_fill(cr);
    } else {
        cairo_save(cr);
        cairo_rectangle(cr, a.x, a.y, b.x - a.x, b.y - a.y);
        cairo_clip(cr);
        constexpr double square = 8;
        for (double y = a.y, row = 0; y < b.y; y += square, ++row)
            for (double x = a.x, col = 0; x < b.x; x += square, ++col) {
                const double shade = static_cast<int>(row + col) % 2 ? 0.8 : 0.95;
                cairo_set_source_rgb(cr, shade, shade, shade);
                cairo_rectangle(cr, x, y, square, square);
                cairo_fill(cr);
            }
        cairo_restore(cr);
    }
    {
        // The face is drawn within its canvas, as it will be rendered.
        cairo_save(cr);
        cairo_rectangle(cr, a.x, a.y, b.x - a.x, b.y - a.y);
        cairo_clip(cr);
        CairoRenderer r(cr);
        r.save();
        r.transform(v);
        Pose shown = state_.pose();
        // Hidden layers stay out of the editor's view only.
        std::erase_if(shown.components, [&](const PosedComponent& pc) { return state_.hiddenLayers[static_cast<std::size_t>(pc.layer.order())]; });
        // Components hidden for good are shown faintly, so they can still be found and
        // edited; the Test Mode shows the face as it will play.
        if (!state_.testMode)
            for (auto& pc : shown.components) {
                if (pc.visible) continue;
                bool forGood = false;
                for (int n = pc.node; n >= 0 && !forGood; n = face.nodes()[static_cast<std::size_t>(n)].parent)
                    forGood = face.nodes()[static_cast<std::size_t>(n)].component->hidden;
                if (!forGood) continue;
                pc.visible = true;
                for (auto& d : pc.drawables) d.style.opacity *= 0.25;
            }
        drawPose(r, shown);
        r.restore();
        cairo_restore(cr);
        // What lies beyond the canvas is drawn faintly: it is not rendered, but it is there to
        // be found and brought back (View ▸ Fit shows it). Only what reaches past the canvas
        // is drawn again: most faces lie within it, and this is every paint of a drag.
        std::erase_if(shown.components, [&](const PosedComponent& pc) {
            double stroke = 0; // an outline reaches half its width past the points
            for (const auto& d : pc.drawables) stroke = std::max(stroke, d.style.strokeWidth);
            const Bounds bb = pc.bounds().inflated(stroke / 2 + 1);
            return pc.bounds().empty() || (bb.minX >= 0 && bb.minY >= 0 && bb.maxX <= face.width && bb.maxY <= face.height);
        });
        if (!shown.components.empty()) {
            cairo_save(cr);
            cairo_rectangle(cr, 0, 0, w, h);
            cairo_rectangle(cr, a.x, a.y, b.x - a.x, b.y - a.y);
            cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
            cairo_clip(cr);
            for (auto& pc : shown.components)
                for (auto& d : pc.drawables) d.style.opacity *= 0.35;
            CairoRenderer outside(cr);
            outside.save();
            outside.transform(v);
            drawPose(outside, shown);
            outside.restore();
            cairo_restore(cr);
        }
    }
    drawOverlay(cr, state_, v, overlay_);
    // A faint cross being dragged out of an undriven master.
    if (pendingAt_ && dragRange_) {
        if (const PosedComponent* pc = state_.pose().find(dragRange_->point.component);
            pc && dragRange_->point.index < pc->points.size()) {
            const Point from = v.apply(pc->points[dragRange_->point.index]), to = v.apply(*pendingAt_);
            cairo_set_source_rgba(cr, 0.0, 0.55, 0.1, 0.8);
            cairo_set_line_width(cr, 1);
            cairo_move_to(cr, from.x, from.y);
            cairo_line_to(cr, to.x, to.y);
            cairo_move_to(cr, to.x - 4, to.y - 4);
            cairo_line_to(cr, to.x + 4, to.y + 4);
            cairo_move_to(cr, to.x + 4, to.y - 4);
            cairo_line_to(cr, to.x - 4, to.y + 4);
            cairo_stroke(cr);
        }
    }
    // The polygon tool's points so far, and the segment to the pointer.
    if (!contour_.empty()) {
        cairo_set_source_rgb(cr, 0.9, 0.2, 0.5);
        cairo_set_line_width(cr, 1.5);
        for (std::size_t i = 0; i < contour_.size(); ++i) {
            Point d = v.apply(contour_[i]);
            if (i == 0) cairo_move_to(cr, d.x, d.y);
            else cairo_line_to(cr, d.x, d.y);
        }
        Point hv = v.apply(hover_);
        cairo_line_to(cr, hv.x, hv.y);
        cairo_stroke(cr);
        for (Point p : contour_) {
            Point d = v.apply(p);
            cairo_arc(cr, d.x, d.y, 3, 0, 2 * M_PI);
            cairo_fill(cr);
        }
    }
    cairo_destroy(cr);
    canvas.markDirty();
    wx::toImage(canvas, out);
}

wxImage FaceCanvas::snapshot() {
    wxImage img;
    const wxSize s = GetClientSize();
    render(img, std::max(1, s.x), std::max(1, s.y), view());
    return img;
}

wxImage FaceCanvas::snapshot(int w, int h) {
    wxImage img;
    render(img, w, h, viewFor({w, h}));
    return img;
}

void FaceCanvas::paint(wxPaintEvent&) {
    wxAutoBufferedPaintDC dc(this);
    if (!state_.hasDocument()) return;
    const wxSize s = GetClientSize();
    if (s.x <= 0 || s.y <= 0) return;
    wxImage img;
    render(img, s.x, s.y, view());
    dc.DrawBitmap(wxBitmap(img), 0, 0);
}

void FaceCanvas::press(wxPoint at, bool shift, bool copy) {
    const Point p = toDrawing(at);
    const Pose& pose = state_.pose();
    const Face& face = state_.document().face();
    const double grab = 7 / std::max(1e-9, view().a);
    ++gesture_;
    // Moves are counted from where a pixel puts the pointer, as drags are, so a moved shape
    // lands on the round numbers its drag shows.
    lastDrawing_ = snapped(p);
    if (tool_ != Tool::Select) {
        contour_.push_back(snapped(p));
        Refresh();
        return;
    }
    // The nearest point, among those shown: control points in Test Mode, else the points of
    // what is selected.
    std::optional<PointRef> nearest;
    double best = grab;
    for (const auto& pc : pose.components) {
        bool selected = false;
        for (int n = pc.node; n >= 0 && !selected; n = face.nodes()[static_cast<std::size_t>(n)].parent)
            selected = state_.selection().contains(face.nodes()[static_cast<std::size_t>(n)].component->id);
        if (!selected && !state_.testMode) continue;
        for (std::size_t i = 0; i < pc.points.size(); ++i) {
            const PointKind k = pc.component->points[i].kind;
            if (state_.testMode && k != PointKind::Master && k != PointKind::Slave) continue;
            const double d = distance(pc.points[i], p);
            if (d < best) {
                best = d;
                nearest = PointRef{pc.component->id, i};
            }
        }
    }
    if (!state_.testMode && overlay_.ranges)
        for (const auto& id : state_.selection().ids())
            for (const auto& h : rangeHandles(state_, id))
                if (distance(h.where, p) < best) {
                    best = distance(h.where, p);
                    dragRange_ = h;
                    drag_ = Drag::Range;
                }
    if (drag_ == Drag::Range) return;
    // A selected skeleton's body points are shaped directly (outside Test Mode).
    if (!state_.testMode && !nearest)
        for (const auto& pc : pose.components) {
            if (!state_.selection().contains(pc.component->id)) continue;
            for (const auto& set : pc.pointSets)
                for (std::size_t i = 0; i < set.points.size(); ++i)
                    if (distance(set.points[i], p) < best) {
                        best = distance(set.points[i], p);
                        dragPoint_ = PointRef{pc.component->id, i};
                        dragList_ = set.name;
                        drag_ = Drag::ListPoint;
                    }
        }
    if (drag_ == Drag::ListPoint) return;
    // A corner of the selection's box scales it about the opposite corner.
    if (!state_.testMode && !state_.selection().empty() && !nearest) {
        Bounds b = selectionBounds(state_);
        const Point corners[] = {{b.minX, b.minY}, {b.maxX, b.minY}, {b.maxX, b.maxY}, {b.minX, b.maxY}};
        for (int k = 0; k < 4 && !b.empty(); ++k)
            if (distance(corners[k], p) < best) {
                scaleAnchor_ = corners[(k + 2) % 4];
                lastDrawing_ = corners[k];
                drag_ = Drag::Scale;
                return;
            }
    }
    if (nearest) {
        state_.selectedPoint() = nearest;
        dragPoint_ = nearest;
        drag_ = state_.testMode ? Drag::Test : Drag::Point;
        state_.changed(Change::Selection);
        return;
    }
    std::string hit = core::hitTest(pose, p, 3 / std::max(1e-9, view().a));
    // Locked layers cannot be picked.
    if (!hit.empty()) {
        int top = face.topLevelIndexOf(hit);
        if (top >= 0 && state_.lockedLayers[static_cast<std::size_t>(face.components()[static_cast<std::size_t>(top)]->layer.order())]) hit.clear();
    }
    const bool wasSelected = !hit.empty() && [&] {
        for (const auto& id : core::ancestry(face, hit))
            if (state_.selection().contains(id)) return true;
        return false;
    }();
    if (!wasSelected || shift) state_.selection().click(face, hit, shift);
    else reachIn_ = hit; // a press on the selection may start a move; a click reaches in
    state_.selectedPoint().reset();
    drag_ = state_.selection().empty() || state_.testMode ? Drag::None : Drag::Move;
    // Ctrl+drag moves a copy and leaves the original where it was.
    if (copy && drag_ == Drag::Move && !hit.empty()) {
        reachIn_.clear();
        state_.run([&] { state_.selection().set(core::duplicateComponents(state_.document(), state_.selection().ids(), {}, state_.registry())); });
    }
    state_.changed(Change::Selection);
}

void FaceCanvas::drag(wxPoint at) {
    const Point p = snapped(toDrawing(at));
    hover_ = p;
    if (onPointer) onPointer(p);
    const std::string key = "gesture " + std::to_string(gesture_);
    switch (drag_) {
    case Drag::None:
        if (!contour_.empty()) Refresh();
        return;
    case Drag::Pan:
        return;
    case Drag::Move: {
        const Point d = p - lastDrawing_;
        if (d == Point{}) return;
        reachIn_.clear();
        lastDrawing_ = p;
        state_.run([&] { core::moveComponents(state_.document(), state_.selection().ids(), d, key); });
        return;
    }
    case Drag::Scale: {
        // Each step scales by the ratio of the pointer's distance from the anchor now to
        // before, per axis; tiny distances are ignored rather than flatten the selection.
        const Point before = lastDrawing_ - scaleAnchor_, now = p - scaleAnchor_;
        if (std::abs(before.x) < 1e-3 || std::abs(before.y) < 1e-3 || std::abs(now.x) < 1 || std::abs(now.y) < 1) return;
        const double sx = now.x / before.x, sy = now.y / before.y;
        if (sx <= 0 || sy <= 0) return;
        lastDrawing_ = p;
        state_.run([&] { core::scaleComponents(state_.document(), state_.selection().ids(), sx, sy, scaleAnchor_, key); });
        return;
    }
    case Drag::Point:
        state_.run([&] { core::movePoint(state_.document(), dragPoint_->component, dragPoint_->index, p, key); });
        return;
    case Drag::ListPoint: {
        // Into the component's own frame (behaviours and composites), where its points live.
        const PosedComponent* pc = state_.pose().find(dragPoint_->component);
        const Point local = pc ? pc->transform.inverse().apply(p) : p;
        state_.run([&] { core::moveListPoint(state_.document(), dragPoint_->component, dragList_, dragPoint_->index, local, key); });
        return;
    }
    case Drag::Range: {
        const RangeHandle& h = *dragRange_;
        if (h.pending) { // no parameter yet: the cross follows, and release asks for one
            pendingAt_ = p;
            Refresh();
            return;
        }
        const Component* c = state_.document().face().find(h.point.component);
        if (!c) return;
        const ControlPoint& cp = c->points[h.point.index];
        Drive d = h.axis == 'x' ? cp.x : cp.y;
        // The handle moves in the point's own frame along its axis.
        const PosedComponent* pc = state_.pose().find(h.point.component);
        const Point local = pc ? pc->transform.inverse().apply(p) : p;
        (h.atMax ? d.atMax : d.atMin) = h.axis == 'x' ? local.x : local.y;
        if (!d.contains(h.axis == 'x' ? cp.rest.x : cp.rest.y)) return; // a range must keep its rest value
        state_.run([&] { core::setPointDrive(state_.document(), h.point.component, h.point.index, h.axis, d, key); });
        dragRange_->where = p;
        return;
    }
    case Drag::Test: {
        auto r = core::dragControlPoint(state_.document().face(), state_.values(), dragPoint_->component, dragPoint_->index, p);
        state_.setValues(r.values);
        state_.changed(Change::Values);
        return;
    }
    }
}

void FaceCanvas::makeMaster(const PointRef& ref, char axis, std::optional<std::pair<bool, double>> dragged) {
    auto& doc = state_.document();
    const Component* c = doc.face().find(ref.component);
    if (!c || ref.index >= c->points.size()) return;
    const ControlPoint p = c->points[ref.index];
    // The dialog's choices are tried on the face as they change (one step, undone before the
    // next and on Cancel), so the canvas shows the point's range where the choice puts it.
    const Face before = doc.face();
    bool tried = false;
    auto untry = [&] {
        if (!tried) return;
        doc.withdraw();
        tried = false;
    };
    auto preview = [&](const core::MasterSetup& s) {
        untry();
        tried = state_.run([&] { core::makeMaster(doc, ref.component, ref.index, s); });
        state_.selectedPoint() = ref;
        state_.changed(Change::Document | Change::Selection);
        Update();
    };
    std::optional<core::MasterSetup> setup =
        state_.askMaster ? state_.askMaster(ref.component, ref.index, axis) : askMasterSetup(this, before, ref.component, p, axis, preview, [&] {
                      // The point and its range's reach either side, on the screen.
                      const PosedComponent* pc = state_.pose().find(ref.component);
                      const Point at = pc && ref.index < pc->points.size() ? pc->points[ref.index] : p.rest;
                      const wxPoint centre = ClientToScreen(toWindow(at));
                      const int reach = static_cast<int>(std::lround(40 * std::max(1.0, view().a))) + 30;
                      return wxRect(centre.x - reach, centre.y - reach, 2 * reach, 2 * reach);
                  }());
    untry();
    if (!setup) {
        state_.changed(Change::Document);
        return;
    }
    if (dragged && setup->axis == axis) {
        // The dragged end lands where it was let go; the other mirrors it (where it moves).
        const double rest = axis == 'x' ? p.rest.x : p.rest.y;
        const double reach = std::abs(dragged->second - rest);
        const bool atMax = dragged->first == (dragged->second > rest);
        const double lo = rest - reach, hi = rest + reach;
        if (setup->atMin != rest) setup->atMin = atMax ? lo : hi;
        if (setup->atMax != rest) setup->atMax = atMax ? hi : lo;
    }
    state_.run([&] { core::makeMaster(doc, ref.component, ref.index, *setup); });
}

void FaceCanvas::release() {
    if (dragRange_ && dragRange_->pending && pendingAt_ && state_.hasDocument()) {
        const RangeHandle h = *dragRange_;
        const PosedComponent* pc = state_.pose().find(h.point.component);
        const Point local = pc ? pc->transform.inverse().apply(*pendingAt_) : *pendingAt_;
        const Component* c = state_.document().face().find(h.point.component);
        pendingAt_.reset();
        drag_ = Drag::None;
        dragRange_.reset();
        if (c && h.point.index < c->points.size()) {
            const Point rest = c->points[h.point.index].rest;
            const Point d = local - rest;
            const char axis = std::abs(d.x) > std::abs(d.y) ? 'x' : 'y';
            // Dragged past the rest: that cross became the other end.
            const double at = axis == 'x' ? local.x : local.y;
            const bool grabbedMax = axis == h.axis ? h.atMax : at > (axis == 'x' ? rest.x : rest.y);
            if (std::abs(axis == 'x' ? d.x : d.y) > 1e-9) makeMaster(h.point, axis, std::pair{grabbedMax, at});
        }
        Refresh();
        return;
    }
    pendingAt_.reset();
    if (!reachIn_.empty() && state_.hasDocument()) {
        state_.selection().click(state_.document().face(), reachIn_, false);
        state_.changed(Change::Selection);
    }
    reachIn_.clear();
    drag_ = Drag::None;
    dragRange_.reset();
    if (state_.hasDocument()) state_.document().history().breakMerge();
}

void FaceCanvas::finishContour() {
    const bool closed = tool_ == Tool::Polygon;
    if (contour_.size() < (closed ? 3u : 2u)) {
        contour_.clear();
        Refresh();
        return;
    }
    ComponentPtr c = state_.registry().create(closed ? "chartoon.polygon" : "chartoon.polyline");
    c->id = closed ? "polygon" : "polyline";
    for (Point p : contour_) {
        ControlPoint cp;
        cp.kind = PointKind::Frozen;
        cp.rest = p;
        c->points.push_back(cp);
    }
    contour_.clear();
    std::string id;
    state_.run([&] { id = core::addComponent(state_.document(), c); });
    state_.selection().set({id});
    setTool(Tool::Select);
    state_.changed(Change::Selection);
}

void FaceCanvas::mouse(wxMouseEvent& e) {
    if (!state_.hasDocument()) return;
    const wxEventType t = e.GetEventType();

    if (t == wxEVT_MOUSEWHEEL) {
        zoomBy(e.GetWheelRotation() > 0 ? 1.15 : 1 / 1.15);
    } else if (t == wxEVT_LEFT_DOWN) {
        SetFocus();
        if (!HasCapture()) CaptureMouse();
        press(e.GetPosition(), e.ShiftDown(), e.ControlDown());
    } else if (t == wxEVT_LEFT_DCLICK) {
        // The second press of a quick pair comes as a double-click: for the select tool it is
        // a press like any other (it is how one reaches into a composite).
        if (tool_ != Tool::Select) {
            finishContour();
        } else {
            if (!HasCapture()) CaptureMouse();
            press(e.GetPosition(), e.ShiftDown());
        }
    } else if (t == wxEVT_LEFT_UP) {
        if (HasCapture()) ReleaseMouse();
        release();
    } else if (t == wxEVT_MIDDLE_DOWN) {
        drag_ = Drag::Pan;
        panStart_ = e.GetPosition();
    } else if (t == wxEVT_MIDDLE_UP) {
        drag_ = Drag::None;
    } else if (t == wxEVT_MOTION) {
        if (drag_ == Drag::Pan) {
            pan_ += Point{double(e.GetPosition().x - panStart_.x), double(e.GetPosition().y - panStart_.y)};
            panStart_ = e.GetPosition();
            Refresh();
        }
        drag(e.GetPosition());
    } else if (t == wxEVT_RIGHT_DOWN) {
        // On a point, of any component, selected or not, in Test Mode too: the point's
        // operations. Elsewhere, what a click there selects.
        if (!grabPointForMenu(e.GetPosition())) {
            press(e.GetPosition(), false);
            release();
        }
        contextMenu(e.GetPosition());
    }
}

void FaceCanvas::key(wxKeyEvent& e) {
    if (tool_ != Tool::Select && (e.GetKeyCode() == WXK_RETURN || e.GetKeyCode() == WXK_NUMPAD_ENTER)) return finishContour();
    if (e.GetKeyCode() == WXK_ESCAPE) {
        setTool(Tool::Select);
        return;
    }
    // GTK does not deliver menu accelerators without a modifier, so the canvas takes the
    // drawing keys itself (only while it has the focus: typing P in a text field types P).
    if (e.GetModifiers() == wxMOD_NONE && !state_.testMode) {
        if (e.GetKeyCode() == 'P') return setTool(Tool::Polygon);
        if (e.GetKeyCode() == 'L') return setTool(Tool::Polyline);
    }
    e.Skip();
}

namespace {

// A new point halfway to the next one, frozen: what "Add a point after this one" inserts.
ControlPoint pointAfter(const Component& c, std::size_t index) {
    ControlPoint np = c.points[index];
    np.kind = PointKind::Frozen;
    np.x = np.y = Drive{};
    np.master.clear();
    np.id.clear();
    np.rest = lerp(np.rest, c.points[(index + 1) % c.points.size()].rest, 0.5);
    return np;
}

// Whether the type's own check accepts the component with that point added after (or
// removed): the menu offers only what the type allows (an ellipse has exactly three points).
bool acceptsPointChange(const Component& c, std::size_t index, bool add) {
    try {
        return guarded(c, "trying a point on", [&] {
            ComponentPtr trial = clone(c);
            if (add) trial->insertPoint("", index + 1, pointAfter(c, index));
            else trial->removePoint("", index);
            const XmlReader r("");
            Diagnostics before, after;
            c.check(r, before);
            trial->check(r, after);
            return after.errors().size() <= before.errors().size();
        });
    } catch (const Error&) {
        return false;
    }
}

} // namespace

std::vector<FaceCanvas::MenuItem> FaceCanvas::menuItems() {
    std::vector<MenuItem> items;
    if (!state_.hasDocument()) return items;
    auto& sel = state_.selection();
    auto& doc = state_.document();
    auto item = [&](const std::string& label, std::function<void()> fn) { items.push_back({label, std::move(fn)}); };
    auto separator = [&] { items.push_back({"", {}}); };
    if (auto pt = state_.selectedPoint()) {
        const PointRef p = *pt;
        const Component* pc = doc.face().find(p.component);
        if (!pc || p.index >= pc->points.size()) return items;
        const PointKind now = pc->points[p.index].kind;
        // The kinds it is not already.
        if (now != PointKind::Master) item("Make master (control point)…", [this, p] { makeMaster(p, 'y'); });
        for (auto [kind, label] : {std::pair{PointKind::Frozen, "Make frozen"}, std::pair{PointKind::Fixed, "Make fixed"}})
            if (now != kind) item(label, [&, p, kind = kind] { state_.run([&] { core::setPointKind(doc, p.component, p.index, kind); }); });
        if (acceptsPointChange(*pc, p.index, false))
            item("Delete point", [&, p] { state_.run([&] { core::deletePoint(doc, p.component, p.index); }); });
        if (acceptsPointChange(*pc, p.index, true))
            item("Add a point after this one", [&, p] {
                const ControlPoint np = pointAfter(*doc.face().find(p.component), p.index);
                state_.run([&] { core::addPoint(doc, p.component, p.index + 1, np); });
            });
        // Only types whose points are joined by segments offer them (a skeleton's own are
        // the skeleton drawing's; its body's are shaped in its properties).
        if (const Component* c = doc.face().find(p.component);
            c && guarded(*c, "listing the segments of", [&] { return c->hasSegments("") && static_cast<int>(p.index) < c->segmentCount(""); })) {
            const int seg = static_cast<int>(p.index);
            const bool smooth = guarded(*c, "reading a segment of", [&] { return c->segmentFlag("", seg, SegmentFlag::Smooth); });
            const bool hidden = guarded(*c, "reading a segment of", [&] { return c->segmentFlag("", seg, SegmentFlag::Invisible); });
            item(smooth ? "Straighten the segment after it" : "Smooth the segment after it", [&, p, seg, smooth] {
                state_.run([&] { core::setSegmentFlag(doc, p.component, "", seg, SegmentFlag::Smooth, !smooth); });
            });
            item(hidden ? "Show the segment after it" : "Hide the segment after it", [&, p, seg, hidden] {
                state_.run([&] { core::setSegmentFlag(doc, p.component, "", seg, SegmentFlag::Invisible, !hidden); });
            });
        }
        separator();
    }
    if (!sel.empty()) {
        const auto ids = sel.ids();
        if (ids.size() == 1)
            if (const Component* c = doc.face().find(ids.front()))
                for (const auto& a : guarded(*c, "listing the operations of", [&] { return c->actions(); })) item(a.label, [&, id = ids.front(), key = a.key] { state_.run([&] { core::runAction(doc, id, key); }); });
        item("Flip left-right", [&, ids] { state_.run([&] { core::flipComponents(doc, ids, true); }); });
        item("Flip upside down", [&, ids] { state_.run([&] { core::flipComponents(doc, ids, false); }); });
        item("Duplicate", [&, ids] { state_.run([&] { sel.set(core::duplicateComponents(doc, ids, {10, 10}, state_.registry())); }); });
        item("Group", [&, ids] { state_.run([&] { sel.set({core::group(doc, ids, "group", state_.registry())}); }); });
        if (ids.size() == 1 && doc.face().indexOf(ids.front()) >= 0 && !doc.face().find(ids.front())->children().empty())
            item("Ungroup", [&, id = ids.front()] { state_.run([&] { sel.set(core::ungroup(doc, id)); }); });
        item("Delete", [&, ids] { state_.run([&] { core::removeComponents(doc, ids); }); });
    }
    return items;
}

bool FaceCanvas::grabPointForMenu(wxPoint at) {
    if (tool_ != Tool::Select || !state_.hasDocument()) return false;
    const Point p = toDrawing(at);
    const Face& face = state_.document().face();
    std::optional<PointRef> nearest;
    double best = 7 / std::max(1e-9, view().a);
    for (const auto& pc : state_.pose().components) {
        if (!pc.visible) continue;
        const int top = face.topLevelIndexOf(pc.component->id);
        if (top >= 0 && state_.lockedLayers[static_cast<std::size_t>(face.components()[static_cast<std::size_t>(top)]->layer.order())]) continue;
        for (std::size_t i = 0; i < pc.points.size(); ++i)
            if (const double d = distance(pc.points[i], p); d < best) {
                best = d;
                nearest = PointRef{pc.component->id, i};
            }
    }
    if (!nearest) return false;
    state_.selection().set({nearest->component});
    state_.selectedPoint() = nearest;
    state_.changed(Change::Selection);
    return true;
}

void FaceCanvas::contextMenu(wxPoint at) {
    std::vector<MenuItem> items;
    try {
        items = menuItems();
    } catch (const Error& e) {
        if (state_.onError) state_.onError(e.what());
        return;
    }
    wxMenu menu;
    std::vector<std::function<void()>> actions;
    for (auto& it : items) {
        if (it.label.empty()) {
            menu.AppendSeparator();
            continue;
        }
        menu.Append(static_cast<int>(wxID_HIGHEST + 1 + actions.size()), wxString::FromUTF8(it.label));
        actions.push_back(std::move(it.run));
    }
    if (actions.empty()) return;
    const int chosen = GetPopupMenuSelectionFromUser(menu, at);
    if (chosen >= wxID_HIGHEST + 1 && chosen < wxID_HIGHEST + 1 + static_cast<int>(actions.size()))
        actions[static_cast<std::size_t>(chosen - wxID_HIGHEST - 1)]();
}

} // namespace chartoon::studio
