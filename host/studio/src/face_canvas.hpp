// The editing surface: the face drawn by the Cairo renderer with the editor's overlay, and
// the mouse gestures — select, move, drag points and range handles, Test Mode drags, and
// the polygon tool.
#pragma once

#include "canvas_overlay.hpp"
#include "studio_state.hpp"

#include <wx/panel.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace chartoon::studio {

class FaceCanvas : public wxPanel {
public:
    enum class Tool { Select, Polygon, Polyline };

    FaceCanvas(wxWindow* parent, StudioState& state);

    void setTool(Tool t);
    Tool tool() const { return tool_; }
    OverlayOptions& overlay() { return overlay_; }
    bool snap = false;

    void zoomBy(double factor);
    // Shows the face's canvas and every component wholly off it (View ▸ Fit).
    void fit();
    // A right-click's point: the nearest control point of any visible, unlocked component
    // under `at` becomes the selected point (its component selected). False when none is near.
    bool grabPointForMenu(wxPoint at);
    // Drawing ↔ window pixels.
    Affine view() const;
    Affine viewFor(wxSize size) const;
    Point toDrawing(wxPoint p) const;
    wxPoint toWindow(Point p) const;
    // The canvas as it is drawn now (for screenshots and tests).
    wxImage snapshot();
    // The same drawing at a given size, independent of the window's (for goldens).
    wxImage snapshot(int w, int h);
    std::function<void(Point)> onPointer; // drawing coordinates under the pointer

    // Gestures, also callable by tests: press, drag, release in window pixels.
    void press(wxPoint p, bool shift, bool copy = false);
    void drag(wxPoint p);
    void release();
    void finishContour(); // the polygon tool's points become a component
    // The context menu for what is selected (a point, components), in order; an empty label
    // is a separator. Tests run entries by label.
    struct MenuItem {
        std::string label;
        std::function<void()> run;
    };
    std::vector<MenuItem> menuItems();

private:
    void paint(wxPaintEvent&);
    void render(wxImage& out, int w, int h, const Affine& view);
    void mouse(wxMouseEvent& e);
    void key(wxKeyEvent& e);
    void contextMenu(wxPoint at);
    Point snapped(Point p) const;
    // Asks for the parameter of a new master (the hook, else a dialog) and makes it, with the
    // range end `dragged` (local coordinates) when it comes from dragging a faint cross.
    void makeMaster(const PointRef& p, char axis, std::optional<std::pair<bool, double>> dragged = std::nullopt);

    StudioState& state_;
    Tool tool_ = Tool::Select;
    OverlayOptions overlay_;
    double zoom_ = 1;
    Point pan_;
    // The gesture under way.
    enum class Drag { None, Move, Point, Range, Test, Pan, Scale, ListPoint } drag_ = Drag::None;
    std::string dragList_; // the point list of a ListPoint drag ("body")
    Point scaleAnchor_; // the corner opposite the one dragged
    Point lastDrawing_;
    wxPoint panStart_;
    std::optional<PointRef> dragPoint_;
    std::optional<RangeHandle> dragRange_;
    std::optional<Point> pendingAt_; // where a faint cross is being dragged to
    int gesture_ = 0;
    std::string reachIn_; // pressed on what is selected: released without moving, go one level in
    std::vector<Point> contour_; // the polygon tool's points so far
    Point hover_;
};

} // namespace chartoon::studio
