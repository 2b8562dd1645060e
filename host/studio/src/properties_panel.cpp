#include "properties_panel.hpp"

#include <chartoon/core/commands.hpp>
#include <chartoon/core/commit.hpp>
#include <chartoon/face.hpp>
#include <chartoon/plugin_call.hpp>
#include <chartoon/property.hpp>
#include <chartoon/xml.hpp>

#include <wx/propgrid/advprops.h>
#include <wx/propgrid/propgrid.h>
#include <wx/sizer.h>
#include <wx/stattext.h>

#include <algorithm>

namespace chartoon::studio {

namespace {

wxColour toWx(Colour c) { return wxColour(c.r, c.g, c.b, c.a); }

// A grid that tells why a typed value cannot be read (a word in a number's field) under itself,
// as every other refusal is told, instead of in a modal box.
class ReasonGrid : public wxPropertyGrid {
public:
    ReasonGrid(wxWindow* parent, std::function<void(const std::string&)> tell)
        : wxPropertyGrid(parent, wxID_ANY, wxDefaultPosition, wxDefaultSize, wxPG_SPLITTER_AUTO_CENTER | wxPG_DEFAULT_STYLE), tell_(std::move(tell)) {}

protected:
    void DoShowPropertyError(wxPGProperty* p, const wxString&) override {
        // wx's own words ("You have entered invalid value") say nothing of the field: ours do.
        const bool number = p->IsKindOf(wxCLASSINFO(wxFloatProperty)) || p->IsKindOf(wxCLASSINFO(wxIntProperty));
        tell_(p->GetLabel().utf8_string() + ": " + (number ? std::string("that is not a number") : std::string("not a value it can take")) +
              " (Esc puts back " + p->GetValueAsString().utf8_string() + ")");
    }

private:
    std::function<void(const std::string&)> tell_;
};

wxArrayString layerNames() {
    wxArrayString names;
    for (int i = 0; i < 10; ++i) names.Add(wxString::Format("bg%d", i));
    for (int i = 0; i < 10; ++i) names.Add(wxString::Format("fg%d", i));
    return names;
}

} // namespace

PropertiesPanel::PropertiesPanel(wxWindow* parent, StudioState& state) : wxPanel(parent, wxID_ANY), state_(state) {
    SetName("properties");
    grid_ = new ReasonGrid(this, [this](const std::string& why) { showReason(why); });
    // A value that cannot be read stays in its field, marked, until it is mended or Esc undoes
    // it; the reason is shown below (ReasonGrid), not in a box.
    grid_->SetValidationFailureBehavior(wxPG_VFB_STAY_IN_PROPERTY | wxPG_VFB_MARK_CELL | wxPG_VFB_SHOW_MESSAGE);
    reasonText_ = new wxStaticText(this, wxID_ANY, "");
    reasonText_->SetForegroundColour(wxColour(170, 30, 30));
    reasonText_->SetName("properties-reason");
    auto* sizer = new wxBoxSizer(wxVERTICAL);
    sizer->Add(grid_, 1, wxEXPAND);
    sizer->Add(reasonText_, 0, wxEXPAND | wxALL, 4);
    SetSizer(sizer);
    reasonText_->Hide();
    grid_->Bind(wxEVT_PG_CHANGED, &PropertiesPanel::changed, this);
    state_.listen([this](int changes) {
        // Another object to show (every edit signals the selection too: it may prune it), or
        // a change of what is shown.
        const bool other = (changes & static_cast<int>(Change::Selection)) &&
                           (state_.selection().ids() != shownIds_ || state_.selectedPoint() != shownPoint_);
        const core::ChangeSet* cs = state_.documentChanges();
        const bool changed = (changes & static_cast<int>(Change::Document)) && (!cs || shows(*cs));
        if (other || changed) rebuild();
    });
}

void PropertiesPanel::showReason(const std::string& why) {
    reason_ = why;
    reasonText_->SetLabel(wxString::FromUTF8(why));
    reasonText_->Wrap(std::max(120, GetClientSize().x - 8));
    reasonText_->Show(!why.empty());
    Layout();
}

bool PropertiesPanel::attempt(const std::string& label, const std::function<void()>& edit) {
    std::string why;
    if (state_.run(edit, why)) {
        showReason("");
        return true;
    }
    showReason(label + ": " + why);
    // The grid still shows what was typed: back to what the face keeps, the reason kept.
    CallAfter([this] {
        keepReason_ = true;
        rebuild();
    });
    return false;
}

bool PropertiesPanel::shows(const core::ChangeSet& cs) const {
    if (cs.profile) return true; // parameter choices
    if (state_.selectedPoint()) return cs.touches(state_.selectedPoint()->component);
    if (state_.selection().ids().size() == 1) {
        if (!cs.touches(state_.selection().ids().front())) return false;
        // Moving or reshaping (points only) changes nothing the grid shows for a component.
        return std::any_of(cs.aspects.begin(), cs.aspects.end(), [](const std::string& a) { return a != "points"; }) ||
               !cs.added.empty() || !cs.removed.empty();
    }
    return state_.selection().empty() && cs.face;
}

void PropertiesPanel::rebuild() {
    if (building_ || !state_.hasDocument()) return;
    // A refusal's reason is about the field it was given for: another object shown, it goes.
    if (!keepReason_ && (state_.selection().ids() != shownIds_ || state_.selectedPoint() != shownPoint_)) showReason("");
    keepReason_ = false;
    const Face& face = state_.document().face();
    ++rebuilds_;
    shownIds_ = state_.selection().ids();
    shownPoint_ = state_.selectedPoint();
    building_ = true;
    grid_->Clear();
    if (state_.selection().empty() && !state_.selectedPoint()) {
        // Nothing selected: the face itself.
        grid_->Append(new wxPropertyCategory("Face"));
        grid_->Append(new wxStringProperty("Name", "face.name", wxString::FromUTF8(face.name)));
        grid_->Append(new wxFloatProperty("Canvas width", "face.width", face.width));
        grid_->Append(new wxFloatProperty("Canvas height", "face.height", face.height));
        grid_->Append(new wxBoolProperty("Background", "face.hasBackground", face.background.has_value()));
        grid_->Append(new wxColourProperty("Background colour", "face.background", toWx(face.background.value_or(Colour{255, 255, 255, 255}))));
    }
    wxArrayString params;
    params.Add("(none)");
    for (const auto& p : face.profile.parameters()) params.Add(wxString::FromUTF8(p.id));
    if (auto pt = state_.selectedPoint()) {
        const Component* c = face.find(pt->component);
        if (c && pt->index < c->points.size()) {
            const ControlPoint& p = c->points[pt->index];
            grid_->Append(new wxPropertyCategory(wxString::Format("Point %zu of %s", pt->index, wxString::FromUTF8(c->id))));
            wxArrayString kinds;
            for (const char* k : {"master", "slave", "frozen", "fixed"}) kinds.Add(k);
            grid_->Append(new wxEnumProperty("Kind", "pt.kind", kinds, wxArrayInt(), static_cast<int>(p.kind)));
            grid_->Append(new wxStringProperty("Id", "pt.id", wxString::FromUTF8(p.id)));
            grid_->Append(new wxStringProperty("Label", "pt.label", wxString::FromUTF8(p.label)));
            grid_->Append(new wxFloatProperty("Granularity", "pt.step", p.step));
            if (p.kind == PointKind::Slave) grid_->Append(new wxStringProperty("Master", "pt.master", wxString::FromUTF8(p.master)));
            for (char axis : {'x', 'y'}) {
                const Drive& d = axis == 'x' ? p.x : p.y;
                int sel = 0;
                if (d.active())
                    if (auto i = face.profile.indexOf(d.parameter)) sel = static_cast<int>(*i) + 1;
                const std::string a(1, axis);
                grid_->Append(new wxEnumProperty(a + " parameter", "pt." + a + ".param", params, wxArrayInt(), sel));
                // The ends only of an axis a parameter drives: an axis without one has no range
                // to show (its rest is the point's place).
                if (d.active()) {
                    grid_->Append(new wxFloatProperty(a + " at min", "pt." + a + ".min", d.atMin));
                    grid_->Append(new wxFloatProperty(a + " at max", "pt." + a + ".max", d.atMax));
                }
            }
        }
    } else if (state_.selection().ids().size() == 1) {
        const Component* c = face.find(state_.selection().ids().front());
        if (c) {
            grid_->Append(new wxPropertyCategory(wxString::FromUTF8(c->type().displayName + " " + c->id)));
            grid_->Append(new wxStringProperty("Id", "c.id", wxString::FromUTF8(c->id)))
                ->SetHelpString("Renaming updates every slave that names this component's points");
            auto* layer = grid_->Append(new wxEnumProperty("Layer", "layer", layerNames(), wxArrayInt(), c->layer.order()));
            if (face.indexOf(c->id) < 0) layer->Enable(false); // a part draws in its composite's layer
            std::vector<PropertySpec> specs = styleProperties();
            for (const auto& s : c->type().properties) specs.push_back(s);
            for (const auto& s : specs) {
                std::optional<std::string> value;
                try {
                    value = guarded(*c, "reading a property of", [&] { return c->property(s.key); });
                } catch (const Error& e) {
                    if (state_.onError) state_.onError(e.what());
                }
                if (!value) continue;
                const wxString label = wxString::FromUTF8(s.label), key = wxString::FromUTF8("p." + s.key);
                wxPGProperty* prop = nullptr;
                using K = PropertySpec::Kind;
                switch (s.kind) {
                case K::Boolean: prop = new wxBoolProperty(label, key, *value == "true"); break;
                case K::Colour: {
                    auto col = Colour::parse(*value);
                    prop = new wxColourProperty(label, key, toWx(col.value_or(Colour{})));
                    break;
                }
                case K::Number:
                case K::Integer: prop = new wxFloatProperty(label, key, parseNumber(*value).value_or(0)); break;
                case K::Choice: {
                    wxArrayString choices;
                    int sel = 0;
                    for (std::size_t i = 0; i < s.choices.size(); ++i) {
                        choices.Add(wxString::FromUTF8(s.choices[i]));
                        if (s.choices[i] == *value) sel = static_cast<int>(i);
                    }
                    prop = new wxEnumProperty(label, key, choices, wxArrayInt(), sel);
                    break;
                }
                case K::File:
                    prop = new wxFileProperty(label, key, wxString::FromUTF8(*value));
                    prop->SetAttribute(wxPG_FILE_SHOW_FULL_PATH, true); // which file, not only its name
                    break;
                case K::Text: prop = new wxStringProperty(label, key, wxString::FromUTF8(*value)); break;
                }
                prop->SetHelpString(wxString::FromUTF8(s.description));
                grid_->Append(prop);
            }
        }
    }
    building_ = false;
}

void PropertiesPanel::changed(wxPropertyGridEvent& e) {
    if (building_) return;
    const std::string key = e.GetPropertyName().utf8_string();
    wxPGProperty* prop = e.GetProperty();
    auto& doc = state_.document();
    const Face& face = doc.face();
    if (key.rfind("face.", 0) == 0) {
        std::string name = face.name;
        double w = face.width, h = face.height;
        std::optional<Colour> bg = face.background;
        if (key == "face.name") name = prop->GetValueAsString().utf8_string();
        else if (key == "face.width") w = prop->GetValue().GetDouble();
        else if (key == "face.height") h = prop->GetValue().GetDouble();
        else if (key == "face.hasBackground") bg = prop->GetValue().GetBool() ? std::optional<Colour>(bg.value_or(Colour{255, 255, 255, 255})) : std::nullopt;
        else if (key == "face.background") {
            wxColour c;
            c << prop->GetValue();
            bg = Colour{c.Red(), c.Green(), c.Blue(), 255};
        }
        attempt(prop->GetLabel().utf8_string(), [&] { core::setFaceInfo(doc, name, w, h, bg); });
        return;
    }
    if (key.rfind("pt.", 0) == 0 && state_.selectedPoint()) {
        const PointRef pt = *state_.selectedPoint();
        const ControlPoint p = face.find(pt.component)->points[pt.index];
        if (key == "pt.kind") {
            const auto kind = static_cast<PointKind>(prop->GetValue().GetLong());
            // A new slave follows the nearest master of its component, if it has one.
            std::string master;
            if (kind == PointKind::Slave)
                for (const auto& q : face.find(pt.component)->points)
                    if (q.kind == PointKind::Master && !q.id.empty()) master = q.id;
            attempt(prop->GetLabel().utf8_string(), [&] { core::setPointKind(doc, pt.component, pt.index, kind, master); });
        } else if (key == "pt.id") {
            attempt(prop->GetLabel().utf8_string(), [&] { core::setPointId(doc, pt.component, pt.index, prop->GetValueAsString().utf8_string()); });
        } else if (key == "pt.label") {
            attempt(prop->GetLabel().utf8_string(), [&] { core::setPointLabel(doc, pt.component, pt.index, prop->GetValueAsString().utf8_string()); });
        } else if (key == "pt.step") {
            attempt(prop->GetLabel().utf8_string(), [&] { core::setPointGranularity(doc, pt.component, pt.index, prop->GetValue().GetDouble()); });
        } else if (key == "pt.master") {
            attempt(prop->GetLabel().utf8_string(), [&] { core::setPointKind(doc, pt.component, pt.index, PointKind::Slave, prop->GetValueAsString().utf8_string()); });
        } else {
            const char axis = key[3];
            Drive d = axis == 'x' ? p.x : p.y;
            const double rest = axis == 'x' ? p.rest.x : p.rest.y;
            if (key.ends_with(".param")) {
                const long i = prop->GetValue().GetLong();
                if (i == 0) d = Drive{};
                else {
                    d.parameter = face.profile[static_cast<std::size_t>(i - 1)].id;
                    if (!d.contains(rest) || d.atMin == d.atMax) d.atMin = rest - 10, d.atMax = rest + 10;
                }
            } else if (key.ends_with(".min")) {
                d.atMin = prop->GetValue().GetDouble();
                // Turning a range round: the other end comes to the rest value first, so that
                // every step keeps the rest inside the range.
                if (!d.contains(rest)) d.atMax = rest;
            } else {
                d.atMax = prop->GetValue().GetDouble();
                if (!d.contains(rest)) d.atMin = rest;
            }
            // One edit, one undo step: the point becomes a master and gets its range together.
            attempt(prop->GetLabel().utf8_string(), [&] {
                core::Commit step(doc);
                if (d.active() && p.kind != PointKind::Master) core::setPointKind(doc, pt.component, pt.index, PointKind::Master);
                core::setPointDrive(doc, pt.component, pt.index, axis, d);
                const std::string what = pt.component + " point " + std::to_string(pt.index) + " along " + std::string(1, axis);
                step.push(d.active() ? "Drive " + what + " by " + d.parameter : "Stop driving " + what);
            });
        }
        return;
    }
    if (state_.selection().ids().size() != 1) return;
    const std::string id = state_.selection().ids().front();
    if (key == "c.id") {
        const std::string to = prop->GetValueAsString().utf8_string();
        if (attempt("Id", [&] { core::renameComponent(doc, id, to); })) {
            state_.selection().set({to});
            state_.changed(Change::Selection);
        }
        return;
    }
    if (key == "layer") {
        const int order = static_cast<int>(prop->GetValue().GetLong());
        Layer l{order < 10 ? Layer::Kind::Background : Layer::Kind::Foreground, order % 10};
        attempt("Layer", [&] { core::setLayer(doc, {id}, l); });
        return;
    }
    if (key.rfind("p.", 0) != 0) return;
    const std::string property = key.substr(2);
    std::string value;
    wxVariant v = prop->GetValue();
    if (v.GetType() == "bool") value = v.GetBool() ? "true" : "false";
    else if (v.GetType() == "double") value = formatNumber(v.GetDouble());
    else if (v.GetType() == "long" && prop->GetChoices().IsOk()) value = prop->GetChoices().GetLabel(static_cast<unsigned>(v.GetLong())).utf8_string();
    else if (v.GetType() == "wxColour") {
        wxColour c;
        c << v;
        value = Colour{c.Red(), c.Green(), c.Blue(), c.Alpha()}.toString();
    } else value = prop->GetValueAsString().utf8_string();
    const std::string label = prop->GetLabel().utf8_string();
    attempt(label, [&] {
        // A number out of its type's range is told with the range (the component only says no).
        const Component* c = face.find(id);
        std::vector<PropertySpec> specs = styleProperties();
        if (c)
            for (const auto& s : c->type().properties) specs.push_back(s);
        for (const auto& s : specs)
            if (s.key == property && (s.kind == PropertySpec::Kind::Number || s.kind == PropertySpec::Kind::Integer) && s.min < s.max && v.GetType() == "double" &&
                (v.GetDouble() < s.min || v.GetDouble() > s.max))
                throw Error(formatNumber(v.GetDouble()) + " was not kept: it is from " + formatNumber(s.min) + " to " + formatNumber(s.max) +
                            (c ? " (it stays " + c->property(property).value_or("") + ")" : std::string()));
        core::setProperty(doc, id, property, value);
    });
}

} // namespace chartoon::studio
