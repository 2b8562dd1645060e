#include "score_canvas.hpp"

#include "operator_dialog.hpp"

#include <chartoon/core/express.hpp>
#include <chartoon/core/part_library.hpp>
#include <chartoon/error.hpp>
#include <chartoon/expression.hpp>
#include <chartoon/player/sound_peaks.hpp>
#include <chartoon/registry.hpp>
#include <chartoon/wx/raster_to_wx.hpp>
#include <chartoon/xml.hpp>

#include <wx/dcbuffer.h>
#include <wx/filedlg.h>
#include <wx/menu.h>
#include <wx/numdlg.h>
#include <wx/textdlg.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace chartoon::studio {

using score::ScoreLayout;

ScoreCanvas::ScoreCanvas(wxWindow* parent, const Registry& registry, core::AnimationDocument doc)
    : wxPanel(parent, wxID_ANY, wxDefaultPosition, wxDefaultSize, wxWANTS_CHARS | wxFULL_REPAINT_ON_RESIZE),
      registry_(registry), doc_(std::move(doc)) {
    SetName("score");
    SetBackgroundStyle(wxBG_STYLE_PAINT);
    Bind(wxEVT_PAINT, &ScoreCanvas::paint, this);
    Bind(wxEVT_LEFT_DOWN, &ScoreCanvas::mouse, this);
    Bind(wxEVT_LEFT_UP, &ScoreCanvas::mouse, this);
    Bind(wxEVT_MOTION, &ScoreCanvas::mouse, this);
    Bind(wxEVT_MOUSEWHEEL, &ScoreCanvas::mouse, this);
    Bind(wxEVT_LEFT_DCLICK, &ScoreCanvas::mouse, this);
    Bind(wxEVT_CONTEXT_MENU, [this](wxContextMenuEvent& e) { contextMenu(ScreenToClient(e.GetPosition())); });
    // Before the menus' accelerators: with the score focused, Ctrl+Z and Delete are the score's.
    Bind(wxEVT_CHAR_HOOK, &ScoreCanvas::key, this);
    Bind(wxEVT_SIZE, [this](wxSizeEvent& e) {
        // The first real size: the time span asked for (a new animation's first 5 s).
        if (showSeconds_ > 0 && e.GetSize().x > 200) {
            const ScoreLayout L = layout();
            view_.timeStart = 0;
            view_.pixelsPerSecond = std::max(1.0, (L.staves().width - 20) / showSeconds_);
            showSeconds_ = 0;
        }
        Refresh();
        e.Skip();
    });
}

void ScoreCanvas::showFirstSeconds(double seconds) {
    showSeconds_ = seconds;
    if (GetClientSize().x > 200) {
        const ScoreLayout L = layout();
        view_.timeStart = 0;
        view_.pixelsPerSecond = std::max(1.0, (L.staves().width - 20) / seconds);
        showSeconds_ = 0;
        Refresh();
    }
}

void ScoreCanvas::setProfile(const Profile* profile) {
    profile_ = profile;
    Refresh();
}

ScoreLayout ScoreCanvas::layout() const {
    const wxSize s = GetClientSize();
    return ScoreLayout(doc_.animation(), profile_, doc_.labels(), view_, std::max(1, s.x), std::max(1, s.y), !doc_.audio().empty());
}

const Parameter* ScoreCanvas::parameter(const std::string& id) const { return profile_ ? profile_->find(id) : nullptr; }

double ScoreCanvas::valueUnder(const ScoreLayout& L, const score::Staff& s, double y) const {
    // A few pixels on a tall staff, fewer on a short one.
    const double reach = std::clamp((s.area.height - 14) / 12.0, 1.0, 3.0);
    for (double special : {s.neutral, s.min, s.max})
        if (std::abs(L.yAt(s, special) - y) <= reach) return special;
    double v = std::clamp(L.valueAt(s, y), s.min, s.max);
    const Parameter* p = parameter(s.parameter);
    if (p && p->step > 0) return core::snapValue(p, v);
    // No more digits than a pixel tells apart: 2 units over 38 pixels is 0.01s, not 0.6842105….
    const double perPixel = (s.max - s.min) / std::max(1, s.area.height - 14);
    return std::clamp(core::roundToPixel(v, perPixel), s.min, s.max);
}

void ScoreCanvas::tellPointer(const ScoreLayout& L, wxPoint p) {
    if (!onPointer) return;
    if (p.x < L.staves().x) return onPointer("");
    // The time a click there gives: the frame's, as the cursor and the knots snap to it.
    const double t = core::snapTime(std::max(0.0, L.timeAt(p.x)), view_.fps);
    std::string text = formatNumber(core::roundToPixel(t, 1e-3)) + " s";
    if (view_.fps > 0) text += " (frame " + std::to_string(static_cast<long>(std::lround(t * view_.fps))) + ")";
    if (const auto* s = L.staffAt(p.x, p.y)) text += "  " + s->parameter + " " + formatNumber(valueUnder(L, *s, p.y));
    if (knots_.size() == 1 && gesture_ == Gesture::MoveKnots) {
        const auto& r = knots_.front();
        if (const Channel* c = doc_.animation().find(r.parameter); c && r.index < c->knots.size())
            text = "knot of " + r.parameter + ": " + formatNumber(c->knots[r.index].time) + " s, " + formatNumber(c->knots[r.index].value);
    }
    onPointer(text);
}

void ScoreCanvas::setCursor(double t) {
    cursor_ = std::max(0.0, t);
    if (onCursor) onCursor(cursor_);
    Refresh();
}

void ScoreCanvas::selectKnots(std::vector<core::KnotRef> k) {
    knots_ = std::move(k);
    Refresh();
}

void ScoreCanvas::selectLabels(std::vector<core::LabelRef> l) {
    labels_ = std::move(l);
    Refresh();
}

std::optional<std::string> ScoreCanvas::ask(const std::string& prompt, const std::string& initial) {
    if (askText) return askText(prompt, initial);
    wxTextEntryDialog d(this, wxString::FromUTF8(prompt), "Animation Editor", wxString::FromUTF8(initial));
    if (d.ShowModal() != wxID_OK) return std::nullopt;
    return d.GetValue().utf8_string();
}

const score::Waveform* ScoreCanvas::waveform() {
    const auto& audio = doc_.audio();
    if (audio != waveOf_) {
        waveOf_ = audio;
        wave_ = {};
        if (!audio.empty()) {
            try {
                const auto p = player::readSoundPeaks(audio);
                wave_.peaks = p.peaks;
                wave_.blockSeconds = p.blockSeconds;
            } catch (const Error& e) {
                lastError = e.what();
                if (onError) onError(lastError);
            }
        }
    }
    return wave_.peaks.empty() ? nullptr : &wave_;
}

void ScoreCanvas::setSlice(double t0, double t1, std::vector<std::string> channels) {
    if (t1 < t0) std::swap(t0, t1);
    slice_ = {{std::max(0.0, t0), std::max(0.0, t1)}};
    sliceChannels_ = std::move(channels);
    Refresh();
}

void ScoreCanvas::clearSlice() {
    slice_.reset();
    sliceChannels_.clear();
    Refresh();
}

std::vector<std::string> ScoreCanvas::sliceTargets() const {
    if (!sliceChannels_.empty()) return sliceChannels_;
    std::vector<std::string> all;
    const ScoreLayout L = layout();
    for (const auto& s : L.staffList()) all.push_back(s.parameter);
    return all;
}

void ScoreCanvas::changed() {
    // A selection of knots that no longer exist is dropped.
    std::erase_if(knots_, [&](const core::KnotRef& r) {
        const Channel* c = doc_.animation().find(r.parameter);
        return !c || r.index >= c->knots.size();
    });
    std::erase_if(labels_, [&](const core::LabelRef& r) { return r.track >= doc_.labels().size() || r.index >= doc_.labels()[r.track].labels.size(); });
    if (onChange) onChange();
    if (onCursor) onCursor(cursor_);
    Refresh();
}

bool ScoreCanvas::run(const std::function<void()>& command) {
    try {
        command();
        lastError.clear();
        changed();
        return true;
    } catch (const Error& e) {
        lastError = e.what();
        if (onError) onError(lastError);
        Refresh();
        return false;
    }
}

void ScoreCanvas::deleteSelection() {
    if (!labels_.empty()) {
        run([&] {
            core::deleteLabels(doc_, labels_);
            labels_.clear();
        });
        return;
    }
    if (knots_.empty()) return;
    run([&] {
        core::deleteKnots(doc_, knots_);
        knots_.clear();
    });
}

void ScoreCanvas::undo() {
    if (doc_.undo()) {
        knots_.clear();
        labels_.clear();
        changed();
    }
}

void ScoreCanvas::redo() {
    if (doc_.redo()) {
        knots_.clear();
        labels_.clear();
        changed();
    }
}

void ScoreCanvas::zoomValues(double factor) {
    view_.valueZoom = std::clamp(view_.valueZoom * factor, 0.3, 8.0);
    Refresh();
}

void ScoreCanvas::fitAll() {
    const ScoreLayout L = layout();
    view_.timeStart = 0;
    view_.pixelsPerSecond = std::max(1.0, (L.staves().width - 20) / L.duration());
    Refresh();
}

void ScoreCanvas::fitSlice() {
    if (!slice_ || slice_->second <= slice_->first) return;
    const ScoreLayout L = layout();
    const double len = slice_->second - slice_->first;
    view_.pixelsPerSecond = std::max(1.0, (L.staves().width - 40) / len);
    view_.timeStart = std::max(0.0, slice_->first - 20 / view_.pixelsPerSecond);
    Refresh();
}

void ScoreCanvas::zoomTime(double factor, double aroundX) {
    const ScoreLayout L = layout();
    const double t = L.timeAt(aroundX);
    view_.pixelsPerSecond = std::clamp(view_.pixelsPerSecond * factor, 0.05, 20000.0);
    view_.timeStart = std::max(0.0, t - (aroundX - L.staves().x) / view_.pixelsPerSecond);
    Refresh();
}

bool ScoreCanvas::applyOperator(const std::string& id, std::map<std::string, std::string> args) {
    const OperatorType* op = registry_.operatorType(id);
    if (!op) {
        lastError = "no operator '" + id + "'";
        if (onError) onError(lastError);
        return false;
    }
    return run([&] {
        OperatorCall call;
        if (op->usesSlice) {
            if (!slice_) throw Error(op->displayName + " works on a slice: drag across the ruler or the staves first");
            call.t0 = slice_->first;
            call.t1 = slice_->second;
            call.channels = sliceTargets();
        }
        call.args = std::move(args);
        call.profile = profile_;
        call.source = clip && !clip->channels.empty() ? clip : nullptr;
        Animation cut;
        call.clip = &cut;
        doc_.apply(*op, call);
        if (!cut.channels.empty() && clip) *clip = std::move(cut);
    });
}

void ScoreCanvas::runOperatorDialog(const std::string& id) {
    const OperatorType* op = registry_.operatorType(id);
    if (!op) return;
    std::optional<std::map<std::string, std::string>> args;
    if (askArguments) args = askArguments(*op);
    else args = askOperatorArguments(this, *op);
    if (args) applyOperator(id, std::move(*args));
}

void ScoreCanvas::copySliceToClip(bool cut) {
    if (!slice_ || !clip) return;
    run([&] {
        *clip = cut ? core::cutSlice(doc_, registry_, profile_, sliceTargets(), slice_->first, slice_->second)
                    : core::copySlice(doc_, registry_, sliceTargets(), slice_->first, slice_->second);
    });
}

void ScoreCanvas::pasteClip(const core::PasteOptions& options) {
    if (!clip) return;
    // At the slice's start, or at the cursor without one.
    const double at = slice_ ? slice_->first : cursor_;
    run([&] { core::pasteSlice(doc_, registry_, profile_, *clip, at, options); });
}

bool ScoreCanvas::insertExpression(const std::filesystem::path& file) {
    return run([&] {
        if (!profile_) throw Error("an expression is played on a face: open one in the Face Editor first");
        const Expression x = loadExpression(file);
        core::insertExpression(doc_, *profile_, x, cursor_);
    });
}

wxImage ScoreCanvas::snapshot() {
    wxImage img;
    const wxSize s = GetClientSize();
    render(img, std::max(1, s.x), std::max(1, s.y));
    return img;
}

void ScoreCanvas::render(wxImage& out, int w, int h) {
    RasterCanvas canvas(w, h);
    cairo_t* cr = cairo_create(canvas.surface());
    const ScoreLayout L(doc_.animation(), profile_, doc_.labels(), view_, w, h, !doc_.audio().empty());
    score::ScoreMarks m;
    m.knots = knots_;
    m.slice = slice_;
    m.sliceChannels = sliceChannels_;
    m.cursor = cursor_;
    m.rubberBand = band_;
    m.labels = labels_;
    m.waveform = waveform();
    score::paintScore(cr, L, doc_.animation(), doc_.labels(), m);
    cairo_destroy(cr);
    canvas.markDirty();
    wx::toImage(canvas, out);
}

void ScoreCanvas::paint(wxPaintEvent&) {
    wxAutoBufferedPaintDC dc(this);
    const wxSize s = GetClientSize();
    if (s.x <= 0 || s.y <= 0) return;
    wxImage img;
    render(img, s.x, s.y);
    dc.DrawBitmap(wxBitmap(img), 0, 0);
}

void ScoreCanvas::mouse(wxMouseEvent& e) {
    const ScoreLayout L = layout();
    const wxPoint p = e.GetPosition();
    if (e.GetEventType() == wxEVT_MOUSEWHEEL) {
        const int steps = e.GetWheelRotation() / std::max(1, e.GetWheelDelta());
        if (e.ControlDown() && e.ShiftDown()) {
            zoomValues(std::pow(1.25, steps));
        } else if (e.ControlDown()) zoomTime(std::pow(1.25, steps), p.x);
        else if (e.ShiftDown()) {
            view_.timeStart = std::max(0.0, view_.timeStart - steps * 60 / view_.pixelsPerSecond);
            Refresh();
        } else {
            view_.scrollY = std::clamp(view_.scrollY - steps * 40, 0, std::max(0, L.contentHeight() - L.staves().height));
            Refresh();
        }
        return;
    }
    if (e.LeftDown() || e.LeftDClick()) {
        SetFocus();
        if (!HasCapture()) CaptureMouse();
        pressAt_ = lastDragAt_ = p;
        moved_ = false;
        band_.reset();
        if (L.overview().contains(p.x, p.y)) {
            gesture_ = Gesture::Overview;
        } else if (L.ruler().contains(p.x, p.y)) {
            // Near the cursor's head: drag the cursor; elsewhere a click places it, a drag selects a slice.
            gesture_ = std::abs(L.xAt(cursor_) - p.x) <= 6 ? Gesture::Cursor : Gesture::RulerSlice;
            if (gesture_ == Gesture::Cursor) setCursor(cursor_);
        } else if (const auto* row = L.labelRowAt(p.x, p.y); row && p.x >= L.staves().x) {
            gesture_ = Gesture::None;
            const auto hit = L.labelAt(doc_.labels(), p.x, p.y);
            if (e.LeftDClick()) {
                // A double click names a label, or makes one where there is none.
                if (hit) {
                    const Label l = doc_.labels()[hit->track].labels[hit->index];
                    if (auto text = ask("Text of the label:", l.text))
                        run([&] { labels_ = {core::setLabel(doc_, *hit, {l.start, l.end, *text})}; });
                } else {
                    const double t = core::snapTime(L.timeAt(p.x), view_.fps);
                    if (auto text = ask("Text of the new label at " + formatNumber(t) + " s:", ""))
                        run([&] { labels_ = {core::addLabel(doc_, row->track, {t, t + 0.25, *text})}; });
                }
                if (HasCapture()) ReleaseMouse();
                return;
            }
            knots_.clear();
            if (hit) {
                const bool was = std::find(labels_.begin(), labels_.end(), *hit) != labels_.end();
                if (e.ShiftDown()) {
                    if (was) std::erase(labels_, *hit);
                    else labels_.push_back(*hit);
                } else {
                    labels_ = {*hit};
                    grabbedLabel_ = *hit;
                    labelFrom_ = doc_.labels()[hit->track].labels[hit->index];
                    // Near an end: retime that end; elsewhere the whole label moves.
                    const double a = L.xAt(labelFrom_.start), b = L.xAt(labelFrom_.end);
                    labelEdge_ = b - a > 10 && std::abs(p.x - b) <= 3 ? 1 : b - a > 10 && std::abs(p.x - a) <= 3 ? -1 : 0;
                    gesture_ = Gesture::MoveLabel;
                    ++dragSerial_;
                    doc_.breakMerge();
                }
            } else if (!e.ShiftDown()) {
                labels_.clear();
            }
            Refresh();
        } else if (const auto* g = L.groupAt(p.x, p.y)) {
            gesture_ = Gesture::None;
            if (view_.collapsedGroups.count(g->group)) view_.collapsedGroups.erase(g->group);
            else view_.collapsedGroups.insert(g->group);
            Refresh();
        } else if (const auto* s = L.staffAt(p.x, p.y); s && p.x >= L.staves().x) {
            pressStaff_ = s->parameter;
            if (auto k = L.knotAt(doc_.animation(), p.x, p.y)) {
                const bool was = std::find(knots_.begin(), knots_.end(), *k) != knots_.end();
                if (e.ShiftDown()) {
                    if (was) std::erase(knots_, *k);
                    else knots_.push_back(*k);
                } else if (!was) {
                    knots_ = {*k};
                }
                // A drag moves the selection by the knot under the pointer, when it is in it.
                gesture_ = std::find(knots_.begin(), knots_.end(), *k) != knots_.end() ? Gesture::MoveKnots : Gesture::None;
                grabbed_ = *k;
                dragRefs_ = knots_;
                dragFrom_.clear();
                for (const auto& r : dragRefs_) dragFrom_.push_back(doc_.animation().find(r.parameter)->knots[r.index]);
                ++dragSerial_;
                doc_.breakMerge();
            } else {
                gesture_ = Gesture::Pending;
                if (!e.ShiftDown()) knots_.clear();
            }
            labels_.clear();
            Refresh();
        } else {
            gesture_ = Gesture::None;
        }
        return;
    }
    if (e.Moving() || e.Dragging()) tellPointer(L, p);
    if (e.Moving()) {
        // Over a label's end it retimes: say so with the pointer.
        wxStockCursor shape = wxCURSOR_ARROW;
        if (const auto hit = L.labelAt(doc_.labels(), p.x, p.y)) {
            const Label& l = doc_.labels()[hit->track].labels[hit->index];
            const double a = L.xAt(l.start), b = L.xAt(l.end);
            shape = b - a > 10 && (std::abs(p.x - a) <= 3 || std::abs(p.x - b) <= 3) ? wxCURSOR_SIZEWE : wxCURSOR_HAND;
        } else if (L.knotAt(doc_.animation(), p.x, p.y)) {
            shape = wxCURSOR_HAND;
        }
        SetCursor(wxCursor(shape));
    }
    // A release where the last move did not reach (a busy machine may not deliver that move
    // before the release) ends the drag there: the knot lands under the pointer.
    const bool finalMove = e.LeftUp() && gesture_ != Gesture::None && p != lastDragAt_;
    if ((e.Dragging() || finalMove) && gesture_ != Gesture::None) {
        lastDragAt_ = p;
        if (std::abs(p.x - pressAt_.x) + std::abs(p.y - pressAt_.y) > 3) moved_ = true;
        switch (gesture_) {
        case Gesture::Overview: {
            const double visible = L.staves().width / view_.pixelsPerSecond;
            view_.timeStart = std::max(0.0, L.overviewTime(p.x) - visible / 2);
            Refresh();
            break;
        }
        case Gesture::Cursor:
            setCursor(core::snapTime(L.timeAt(p.x), view_.fps));
            if (onScrub) onScrub(cursor_);
            break;
        case Gesture::MoveLabel: {
            if (!moved_) break;
            const double dt = core::snapTime(labelFrom_.start + (p.x - pressAt_.x) / view_.pixelsPerSecond, view_.fps) - labelFrom_.start;
            Label l = labelFrom_;
            if (labelEdge_ <= 0) l.start = std::max(0.0, labelFrom_.start + dt);
            if (labelEdge_ >= 0) l.end = labelEdge_ == 0 ? l.start + (labelFrom_.end - labelFrom_.start) : std::max(l.start, labelFrom_.end + dt);
            if (labelEdge_ < 0) l.start = std::min(l.start, l.end);
            // Times as the user meant them: 0.3, not 0.30000000000000004 from 0.31 − 0.01 —
            // rounded before its neighbours stop it, so that it stops exactly at their edges.
            l.start = core::roundToPixel(l.start, 1e-6);
            l.end = core::roundToPixel(l.end, 1e-6);
            // Its neighbours stop it: labels of one track never overlap. (In a track read with
            // overlaps already, the room may not hold the label: it is not held back then.)
            const auto& track = doc_.labels()[grabbedLabel_.track];
            const auto [lo, hi] = core::labelRoom(track, (labelFrom_.start + labelFrom_.end) / 2, grabbedLabel_.index);
            const double length = labelFrom_.end - labelFrom_.start;
            if (lo <= labelFrom_.start && hi >= labelFrom_.end) {
                if (labelEdge_ == 0) {
                    if (l.start < lo) l.start = lo, l.end = lo + length;
                    if (l.end > hi) l.end = hi, l.start = std::max(lo, hi - length);
                } else {
                    l.start = std::clamp(l.start, lo, std::min(hi, std::max(lo, l.end)));
                    l.end = std::clamp(l.end, std::max(lo, l.start), hi);
                }
                // A time the neighbours set (0.31 − 0.22) rounded too, unless that would cross
                // them (5/24 s rounded is a hair before a label ending there).
                auto tidy = [lo = lo, hi = hi](double x) {
                    const double r = core::roundToPixel(x, 1e-6);
                    return r < lo || r > hi ? x : r;
                };
                l.start = tidy(l.start);
                l.end = tidy(l.end);
            }
            run([&] {
                grabbedLabel_ = core::setLabel(doc_, grabbedLabel_, l, "score-label-" + std::to_string(dragSerial_));
                labels_ = {grabbedLabel_};
            });
            break;
        }
        case Gesture::RulerSlice:
            if (moved_) setSlice(core::snapTime(L.timeAt(pressAt_.x), view_.fps), core::snapTime(L.timeAt(p.x), view_.fps), {});
            break;
        case Gesture::MoveKnots: {
            if (!moved_ || dragRefs_.empty()) break;
            const auto* staff = L.staffOf(grabbed_.parameter);
            if (!staff) break;
            // The grabbed knot goes where the pointer is (snapped); the others by as much.
            std::size_t g = 0;
            for (std::size_t i = 0; i < dragRefs_.size(); ++i)
                if (dragRefs_[i] == grabbed_) g = i;
            const Knot from = dragFrom_[g];
            double t = core::snapTime(from.time + (p.x - pressAt_.x) / view_.pixelsPerSecond, view_.fps);
            double v = valueUnder(L, *staff, L.yAt(*staff, from.value) + (p.y - pressAt_.y));
            if (e.ShiftDown()) { // one axis: the one moved more
                if (std::abs(p.x - pressAt_.x) >= std::abs(p.y - pressAt_.y)) v = from.value;
                else t = from.time;
            }
            const double dt = t - from.time, dvShare = (v - from.value) / std::max(1e-12, staff->max - staff->min);
            std::vector<std::pair<core::KnotRef, Knot>> placed;
            for (std::size_t i = 0; i < dragRefs_.size(); ++i) {
                const auto* s = L.staffOf(dragRefs_[i].parameter);
                const double range = s ? s->max - s->min : 2;
                const double nv = i == g ? v : core::snapValue(parameter(dragRefs_[i].parameter), dragFrom_[i].value + dvShare * range);
                placed.push_back({dragRefs_[i], {dragFrom_[i].time + dt, nv}});
            }
            run([&] {
                auto now = core::setKnots(doc_, profile_, placed, placed.size() == 1 ? "Move a knot" : "Move " + std::to_string(placed.size()) + " knots",
                                          "score-drag-" + std::to_string(dragSerial_));
                for (std::size_t i = 0; i < dragRefs_.size(); ++i) {
                    if (dragRefs_[i] == grabbed_) grabbed_ = now[i];
                    dragRefs_[i] = now[i];
                }
                knots_ = dragRefs_;
            });
            break;
        }
        case Gesture::Pending:
        case Gesture::Band:
            if (moved_) {
                gesture_ = Gesture::Band;
                band_ = score::Rect{std::min(p.x, pressAt_.x), std::min(p.y, pressAt_.y), std::abs(p.x - pressAt_.x), std::abs(p.y - pressAt_.y)};
                Refresh();
            }
            break;
        case Gesture::None: break;
        }
        if (!finalMove) return;
    }
    if (e.LeftUp()) {
        if (HasCapture()) ReleaseMouse();
        const Gesture g = gesture_;
        gesture_ = Gesture::None;
        if (g == Gesture::RulerSlice && !moved_) {
            clearSlice();
            setCursor(core::snapTime(L.timeAt(p.x), view_.fps));
        } else if (g == Gesture::Pending && !moved_) {
            // A click on a staff adds a knot there, snapped to a frame and the granularity.
            if (const auto* s = L.staffOf(pressStaff_)) {
                const double t = core::snapTime(L.timeAt(p.x), view_.fps);
                const double v = valueUnder(L, *s, p.y);
                run([&] { knots_ = {core::addKnot(doc_, profile_, s->parameter, {t, v})}; });
            }
        } else if (g == Gesture::Band && band_) {
            // Every knot inside the band, on every staff it crosses; its time span becomes the slice on those staves.
            const double t0 = L.timeAt(band_->x), t1 = L.timeAt(band_->right());
            std::vector<core::KnotRef> found = knots_;
            std::vector<std::string> crossed;
            for (const auto& s : L.staffList()) {
                if (s.area.bottom() <= band_->y || s.area.y >= band_->bottom()) continue;
                crossed.push_back(s.parameter);
                const double v0 = L.valueAt(s, std::max(band_->y, s.area.y)), v1 = L.valueAt(s, std::min(band_->bottom(), s.area.bottom()));
                for (const auto& k : core::knotsIn(doc_.animation(), s.parameter, t0, t1, v1, v0))
                    if (std::find(found.begin(), found.end(), k) == found.end()) found.push_back(k);
            }
            knots_ = std::move(found);
            band_.reset();
            if (!crossed.empty()) setSlice(core::snapTime(t0, view_.fps), core::snapTime(t1, view_.fps), crossed);
            Refresh();
        }
        doc_.breakMerge();
        return;
    }
}

void ScoreCanvas::key(wxKeyEvent& e) {
    const int k = e.GetKeyCode();
    const bool ctrl = e.ControlDown();
    const double frame = view_.fps > 0 ? 1 / view_.fps : 0.04;
    if (!ctrl && k == WXK_SPACE) {
        if (onPlayToggle) onPlayToggle();
    } else if (ctrl && (k == 'Z' || k == 'z')) e.ShiftDown() ? redo() : undo();
    else if (ctrl && (k == 'Y' || k == 'y')) redo();
    else if (k == WXK_DELETE || k == WXK_BACK) deleteSelection();
    else if (k == WXK_LEFT) setCursor(core::snapTime(cursor_ - frame, view_.fps));
    else if (k == WXK_RIGHT) setCursor(core::snapTime(cursor_ + frame, view_.fps));
    else if (k == WXK_HOME) setCursor(0);
    else if (k == WXK_END) setCursor(doc_.animation().duration());
    else if (!ctrl && (k == '+' || k == '=' || k == WXK_NUMPAD_ADD)) zoomTime(1.5, layout().xAt(cursor_));
    else if (!ctrl && (k == '-' || k == WXK_NUMPAD_SUBTRACT)) zoomTime(1 / 1.5, layout().xAt(cursor_));
    else if (!ctrl && (k == 'F' || k == 'f')) e.ShiftDown() ? fitSlice() : fitAll();
    else if (ctrl && (k == WXK_UP || k == WXK_DOWN)) {
        // Taller or shorter staves: the values' zoom.
        zoomValues(k == WXK_UP ? 1.25 : 0.8);
    } else if (k == WXK_PAGEUP || k == WXK_PAGEDOWN || k == WXK_UP || k == WXK_DOWN) {
        const ScoreLayout L = layout();
        const int by = k == WXK_PAGEUP ? -L.staves().height + 40 : k == WXK_PAGEDOWN ? L.staves().height - 40 : k == WXK_UP ? -40 : 40;
        view_.scrollY = std::clamp(view_.scrollY + by, 0, std::max(0, L.contentHeight() - L.staves().height));
        Refresh();
    }
    else if (k == WXK_ESCAPE) {
        knots_.clear();
        labels_.clear();
        clearSlice();
    } else if (ctrl && (k == 'C' || k == 'c')) {
        copySliceToClip(false);
    } else if (ctrl && (k == 'X' || k == 'x')) {
        copySliceToClip(true);
    } else if (ctrl && (k == 'V' || k == 'v')) {
        pasteClip({false, e.ShiftDown(), ""});
    } else if (k == WXK_RETURN && knots_.size() == 1) {
        const core::KnotRef r = knots_.front();
        const Knot kn = doc_.animation().find(r.parameter)->knots[r.index];
        wxTextEntryDialog d(this, wxString::FromUTF8("Time (s) and value of the knot of " + r.parameter + ":"), "Knot",
                            wxString::FromUTF8(formatNumber(kn.time) + " " + formatNumber(kn.value)));
        if (d.ShowModal() != wxID_OK) return;
        std::istringstream in(d.GetValue().utf8_string());
        double t = 0, v = 0;
        if (!(in >> t >> v)) {
            lastError = "give a time and a value, like 1.25 0.5";
            if (onError) onError(lastError);
            return;
        }
        run([&] { knots_ = core::setKnots(doc_, profile_, {{r, {t, v}}}, "Set a knot of " + r.parameter); });
    } else {
        e.Skip();
    }
}

void ScoreCanvas::contextMenu(wxPoint at) {
    const ScoreLayout L = layout();
    wxMenu menu;
    std::vector<std::function<void()>> actions;
    auto add = [&](const std::string& label, std::function<void()> f, bool enabled = true) {
        const int id = wxID_HIGHEST + 100 + static_cast<int>(actions.size());
        menu.Append(id, wxString::FromUTF8(label))->Enable(enabled);
        actions.push_back(std::move(f));
    };
    const bool hasSlice = slice_.has_value(), hasClip = clip && !clip->channels.empty();
    add("Cut slice", [this] { copySliceToClip(true); }, hasSlice && clip);
    add("Copy slice", [this] { copySliceToClip(false); }, hasSlice && clip);
    add("Paste at " + formatNumber(hasSlice ? slice_->first : cursor_) + " s", [this] { pasteClip({}); }, hasClip);
    add("Paste mirrored (left \u2194 right)", [this] { pasteClip({false, true, ""}); }, hasClip);
    add("Paste, pushing later knots back", [this] { pasteClip({true, false, ""}); }, hasClip);
    add("Paste onto other channels\u2026", [this] {
        // Another face's channels: each of the clip's given a target, itself to begin with.
        std::string map;
        for (const auto& ch : clip->channels) map += (map.empty() ? "" : ",") + ch.parameter + "=" + ch.parameter;
        if (auto answer = ask("Paste each channel of the clip onto (source=target, …):", map)) pasteClip({false, false, *answer});
    }, hasClip);
    add("Insert an expression at " + formatNumber(cursor_) + " s\u2026", [this] {
        wxFileDialog d(this, "Insert an expression", wxString::FromUTF8((core::PartLibrary::bundledRepertoire() / "expressions").string()), "",
                       "Expressions (*.ctexpr)|*.ctexpr", wxFD_OPEN | wxFD_FILE_MUST_EXIST);
        if (d.ShowModal() == wxID_OK) insertExpression(d.GetPath().utf8_string());
    });
    add("Delete knots", [this] { deleteSelection(); }, !knots_.empty());
    add("Delete labels", [this] { deleteSelection(); }, !labels_.empty());
    menu.AppendSeparator();
    auto* ops = new wxMenu;
    for (const OperatorType* op : registry_.operatorTypes()) {
        if (op->id == "cut" || op->id == "copy" || op->id == "paste") continue;
        const int id = wxID_HIGHEST + 100 + static_cast<int>(actions.size());
        ops->Append(id, wxString::FromUTF8(op->displayName + (op->arguments.empty() ? "" : "\u2026")), wxString::FromUTF8(op->description))
            ->Enable(hasSlice || !op->usesSlice);
        const std::string opId = op->id;
        actions.push_back([this, opId] { runOperatorDialog(opId); });
    }
    menu.AppendSubMenu(ops, hasSlice ? "Operators on the slice" : "Operators (select a slice first)");
    menu.AppendSeparator();
    if (const auto* s = L.staffAt(at.x, at.y)) {
        const std::string p = s->parameter;
        add("Hide staff " + p, [this, p] {
            view_.hiddenStaves.insert(p);
            Refresh();
        });
        add(view_.solo == p ? "Show every staff" : "Solo staff " + p, [this, p] {
            view_.solo = view_.solo == p ? "" : p;
            Refresh();
        });
    }
    add("Show hidden staves", [this] {
        view_.hiddenStaves.clear();
        view_.solo.clear();
        Refresh();
    }, !view_.hiddenStaves.empty() || !view_.solo.empty());
    add("Fit all\tF", [this] { fitAll(); });
    add("Fit slice\tShift+F", [this] { fitSlice(); }, hasSlice);
    const int chosen = GetPopupMenuSelectionFromUser(menu, at);
    const int index = chosen - wxID_HIGHEST - 100;
    if (chosen != wxID_NONE && index >= 0 && index < static_cast<int>(actions.size())) actions[static_cast<std::size_t>(index)]();
}

} // namespace chartoon::studio
