#include "palette_panel.hpp"

#include <chartoon/cairo_renderer.hpp>
#include <chartoon/core/commands.hpp>
#include <chartoon/core/part_library.hpp>
#include <chartoon/core/parts.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/xml.hpp>
#include <chartoon/part.hpp>
#include <chartoon/registry.hpp>

#include <wx/dnd.h>
#include <wx/filedlg.h>
#include <wx/imaglist.h>
#include <wx/listctrl.h>
#include <wx/sizer.h>
#include <wx/textdlg.h>

namespace chartoon::studio {

namespace {

constexpr int thumb = 56;

wxBitmap thumbnail(const Face& f) {
    RasterCanvas c(thumb, thumb);
    ParameterValues v(f.profile);
    renderPose(pose(f, v), c, fitTransform(f.width, f.height, thumb, thumb), Colour{255, 255, 255, 255});
    wxImage img(thumb, thumb, false);
    unsigned char* rgb = img.GetData();
    for (int y = 0; y < thumb; ++y)
        for (int x = 0; x < thumb; ++x) {
            const unsigned char* px = c.data() + y * c.stride() + x * 4;
            *rgb++ = px[2];
            *rgb++ = px[1];
            *rgb++ = px[0];
        }
    return wxBitmap(img);
}

} // namespace

ComponentPtr makeDefaultComponent(const Registry& r, const std::string& typeId, Point p) {
    ComponentPtr c = r.create(typeId);
    c->id = typeId.substr(typeId.find('.') + 1);
    auto add = [&](Point q, PointKind k = PointKind::Frozen) {
        ControlPoint cp;
        cp.kind = k;
        cp.rest = p + q;
        c->points.push_back(cp);
    };
    if (typeId == "chartoon.ellipse") {
        add({0, 0});
        add({30, 0});
        add({0, -20});
    } else if (typeId == "chartoon.polyline") {
        add({-30, 10});
        add({0, -10});
        add({30, 10});
    } else if (typeId == "chartoon.image" || typeId == "chartoon.composite") {
        return nullptr; // an image needs a file; a composite is made by grouping
    } else if (typeId == "chartoon.point-skeleton" || typeId == "chartoon.edge-skeleton") {
        // The body belongs to the plugin: the component is made from its file form, which
        // the plugin reads (and binds) itself.
        auto n = [&](double v) { return formatNumber(v); };
        const std::string xml = "<component type=\"" + typeId + "\" id=\"" + c->id + "\" body=\"polygon\" smooth=\"0-5\">"
            "<style filled=\"true\" fill=\"#4a2a18\" stroke=\"#2e1a0e\" stroke-width=\"1.5\"/><points>"
            "<point kind=\"fixed\" x=\"" + n(p.x - 30) + "\" y=\"" + n(p.y) + "\"/>"
            "<point kind=\"fixed\" x=\"" + n(p.x) + "\" y=\"" + n(p.y - 6) + "\"/>"
            "<point kind=\"fixed\" x=\"" + n(p.x + 30) + "\" y=\"" + n(p.y) + "\"/></points><body>"
            "<point kind=\"fixed\" x=\"" + n(p.x - 32) + "\" y=\"" + n(p.y - 2) + "\"/>"
            "<point kind=\"fixed\" x=\"" + n(p.x) + "\" y=\"" + n(p.y - 11) + "\"/>"
            "<point kind=\"fixed\" x=\"" + n(p.x + 32) + "\" y=\"" + n(p.y - 2) + "\"/>"
            "<point kind=\"fixed\" x=\"" + n(p.x + 32) + "\" y=\"" + n(p.y + 3) + "\"/>"
            "<point kind=\"fixed\" x=\"" + n(p.x) + "\" y=\"" + n(p.y - 2) + "\"/>"
            "<point kind=\"fixed\" x=\"" + n(p.x - 32) + "\" y=\"" + n(p.y + 3) + "\"/></body></component>";
        XmlDocument doc = readXmlText(xml, "new " + typeId);
        return readComponentXml(doc.root, XmlReader(doc.file), r, ".");
    } else {
        add({-30, -20});
        add({30, -20});
        add({30, 20});
        add({-30, 20});
    }
    return c;
}

PalettePanel::PalettePanel(wxWindow* parent, StudioState& state) : wxPanel(parent, wxID_ANY), state_(state) {
    SetName("palette");
    list_ = new wxListCtrl(this, wxID_ANY, wxDefaultPosition, wxDefaultSize, wxLC_ICON | wxLC_SINGLE_SEL);
    auto* sizer = new wxBoxSizer(wxVERTICAL);
    sizer->Add(list_, 1, wxEXPAND);
    SetSizer(sizer);
    list_->Bind(wxEVT_LIST_ITEM_ACTIVATED, [this](wxListEvent& e) {
        const auto i = static_cast<std::size_t>(e.GetIndex());
        if (i >= items_.size() || !state_.hasDocument()) return;
        const Face& f = state_.document().face();
        insert(items_[i], {f.width / 2, f.height / 2}, this);
    });
    list_->Bind(wxEVT_LIST_BEGIN_DRAG, [this](wxListEvent& e) {
        const auto i = static_cast<std::size_t>(e.GetIndex());
        if (i >= items_.size()) return;
        wxTextDataObject data(wxString::FromUTF8(items_[i]));
        wxDropSource source(data, this);
        source.DoDragDrop(wxDrag_CopyOnly);
    });
    rebuild();
}

void PalettePanel::rebuild() {
    list_->ClearAll();
    items_.clear();
    auto* images = new wxImageList(thumb, thumb);
    for (const auto* t : state_.registry().componentTypes()) {
        ComponentPtr sample = makeDefaultComponent(state_.registry(), t->id, {40, 30});
        if (t->id == "chartoon.image") {
            // No sample to draw without a file: the flower of the repertoire stands in.
            sample = state_.registry().create(t->id);
            if (!sample->setProperty("src", (core::PartLibrary::bundledRepertoire() / "images/flower.png").string())) continue;
            for (Point q : {Point{20, 10}, Point{60, 50}}) {
                ControlPoint cp;
                cp.kind = PointKind::Frozen;
                cp.rest = q;
                sample->points.push_back(cp);
            }
        }
        if (!sample || sample->points.size() < 2) continue;
        Face f;
        f.width = 80;
        f.height = 60;
        sample->id = "sample";
        sample->style.filled = sample->typeId() != "chartoon.polyline";
        sample->style.fill = Colour{0xf2, 0xc9, 0xa5, 255};
        f.add(sample);
        try {
            f.bind();
        } catch (const Error&) {
            continue;
        }
        const int img = images->Add(thumbnail(f));
        list_->InsertItem(list_->GetItemCount(), wxString::FromUTF8(t->displayName), img);
        items_.push_back("type:" + t->id);
    }
    for (const auto& e : state_.library().entries()) {
        try {
            Face f = partAsFace(loadPart(e.file, state_.registry()));
            const int img = images->Add(thumbnail(f));
            list_->InsertItem(list_->GetItemCount(), wxString::FromUTF8(e.name + (e.user ? " (mine)" : "")), img);
            items_.push_back("part:" + e.file.string());
        } catch (const Error&) {
        }
    }
    list_->AssignImageList(images, wxIMAGE_LIST_NORMAL);
}

bool PalettePanel::insert(const std::string& what, Point p, wxWindow* parent) {
    auto& doc = state_.document();
    if (what == "type:chartoon.image") {
        std::optional<std::string> file;
        if (askImage) {
            file = askImage();
        } else {
            wxFileDialog d(parent, "Image for the new component", "", "", "Images (*.png;*.jpg;*.jpeg;*.gif)|*.png;*.jpg;*.jpeg;*.gif",
                           wxFD_OPEN | wxFD_FILE_MUST_EXIST);
            if (d.ShowModal() == wxID_OK) file = d.GetPath().utf8_string();
        }
        if (!file) return false;
        ComponentPtr c = state_.registry().create("chartoon.image");
        c->id = "image";
        if (!c->setProperty("src", *file)) {
            if (state_.onError) state_.onError("cannot read the image " + *file);
            return false;
        }
        for (Point q : {Point{p.x - 32, p.y - 32}, Point{p.x + 32, p.y + 32}}) {
            ControlPoint cp;
            cp.kind = PointKind::Frozen;
            cp.rest = q;
            c->points.push_back(cp);
        }
        std::string id;
        if (!state_.run([&] { id = core::addComponent(doc, c); })) return false;
        state_.selection().set({id});
        state_.changed(Change::Selection);
        return true;
    }
    if (what.rfind("type:", 0) == 0) {
        ComponentPtr c = makeDefaultComponent(state_.registry(), what.substr(5), p);
        if (!c) {
            if (state_.onError) state_.onError("Make a composite by grouping components; an image needs a file (set it in the properties).");
            return false;
        }
        std::string id;
        if (!state_.run([&] { id = core::addComponent(doc, c); })) return false;
        state_.selection().set({id});
        state_.changed(Change::Selection);
        return true;
    }
    if (what.rfind("part:", 0) == 0) {
        Part part;
        try {
            part = loadPart(what.substr(5), state_.registry());
        } catch (const Error& e) {
            if (state_.onError) state_.onError(e.what());
            return false;
        }
        // Parameters are shared when they are the same, unless a prefix keeps them apart.
        std::optional<std::string> prefix;
        if (askPrefix) {
            prefix = askPrefix(part.name);
        } else {
            wxTextEntryDialog d(parent, "Prefix for its parameters and components (e.g. left.), or empty:", "Insert " + wxString::FromUTF8(part.name), "");
            if (d.ShowModal() == wxID_OK) prefix = d.GetValue().utf8_string();
        }
        if (!prefix) return false;
        core::InsertOptions o;
        o.at = p;
        o.prefix = *prefix;
        std::string id;
        if (!state_.run([&] { id = core::insertPart(doc, part, o, state_.registry()); })) return false;
        state_.selection().set({id});
        state_.changed(Change::Selection);
        return true;
    }
    return false;
}

} // namespace chartoon::studio
