#include "palette_panel.hpp"

#include <chartoon/cairo_renderer.hpp>
#include <chartoon/core/commands.hpp>
#include <chartoon/core/part_library.hpp>
#include <chartoon/core/parts.hpp>
#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/xml.hpp>
#include <chartoon/part.hpp>
#include <chartoon/plugin_call.hpp>
#include <chartoon/registry.hpp>

#include <wx/dnd.h>

#include <cstdlib>
#include <wx/filedlg.h>
#include <wx/imaglist.h>
#include <wx/listctrl.h>
#include <wx/sizer.h>
#include <wx/checkbox.h>
#include <wx/dialog.h>
#include <wx/stattext.h>
#include <wx/textctrl.h>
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

NewComponent makeDefaultComponent(const Registry& r, const ComponentType& type, Point p, const std::optional<std::string>& file) {
    NewComponent out;
    try {
        ComponentPtr c = r.create(type.id);
        c->id = type.id.substr(type.id.rfind('.') + 1);
        if (!type.fileProperty.empty()) {
            if (!file) {
                out.refused = "a " + type.displayName + " needs a file first";
                return out;
            }
            if (!guarded(*c, "setting the file of", [&] { return c->setProperty(type.fileProperty, *file); })) {
                out.refused = "cannot use " + *file + " for a " + type.displayName;
                return out;
            }
        }
        out.refused = guarded(*c, "placing", [&] { return c->placeDefault(p, 60); });
        if (!out.refused.empty()) return out;
        // The type's own check has the last word: a default it refuses is not offered.
        Face f;
        f.width = f.height = 1000;
        f.add(c);
        f.bind();
        out.component = std::move(c);
    } catch (const Error& e) {
        out.refused = e.what();
    }
    return out;
}

namespace {

// A refused type's tile: grey, crossed.
wxBitmap refusedTile() {
    wxImage img(thumb, thumb, true);
    unsigned char* rgb = img.GetData();
    for (int y = 0; y < thumb; ++y)
        for (int x = 0; x < thumb; ++x, rgb += 3) {
            const bool cross = std::abs(x - y) < 2 || std::abs(x + y - thumb) < 2;
            const unsigned char v = cross ? 150 : 225;
            rgb[0] = rgb[1] = rgb[2] = v;
        }
    return wxBitmap(img);
}

} // namespace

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
    refused_.clear();
    auto* images = new wxImageList(thumb, thumb);
    for (const auto* t : state_.registry().componentTypes()) {
        // A type that needs a file is drawn with the repertoire's flower; it asks for the
        // real file when placed.
        std::optional<std::string> sample;
        if (!t->fileProperty.empty()) sample = (core::PartLibrary::bundledRepertoire() / "images/flower.png").string();
        NewComponent made = makeDefaultComponent(state_.registry(), *t, {40, 30}, sample);
        int img;
        if (made.component) {
            Face f;
            f.width = 80;
            f.height = 60;
            made.component->id = "sample";
            f.add(made.component);
            try {
                f.bind();
                img = images->Add(thumbnail(f));
            } catch (const Error&) {
                img = images->Add(refusedTile());
            }
        } else {
            img = images->Add(refusedTile());
        }
        list_->InsertItem(list_->GetItemCount(), wxString::FromUTF8(t->displayName + (made.component ? "" : " (unavailable)")), img);
        items_.push_back("type:" + t->id);
        refused_.push_back(made.component ? std::string() : made.refused);
    }
    for (const auto& e : state_.library().entries()) {
        try {
            Face f = partAsFace(loadPart(e.file, state_.registry()));
            const int img = images->Add(thumbnail(f));
            list_->InsertItem(list_->GetItemCount(), wxString::FromUTF8(e.name + (e.user ? " (mine)" : "")), img);
            items_.push_back("part:" + e.file.string());
            refused_.emplace_back();
        } catch (const Error&) {
        }
    }
    list_->AssignImageList(images, wxIMAGE_LIST_NORMAL);
}

bool PalettePanel::insert(const std::string& what, Point p, wxWindow* parent) {
    auto& doc = state_.document();
    if (what.rfind("type:", 0) == 0) {
        const ComponentType* t = state_.registry().componentType(what.substr(5));
        if (!t) return false;
        std::optional<std::string> file;
        if (!t->fileProperty.empty()) {
            if (askFile) {
                file = askFile(*t);
            } else {
                wxFileDialog d(parent, "File for the new " + wxString::FromUTF8(t->displayName), "", "", wxString::FromUTF8(t->fileFilter),
                               wxFD_OPEN | wxFD_FILE_MUST_EXIST);
                if (d.ShowModal() == wxID_OK) file = d.GetPath().utf8_string();
            }
            if (!file) return false;
        }
        NewComponent made = makeDefaultComponent(state_.registry(), *t, p, file);
        if (!made.component) {
            if (state_.onError) state_.onError(t->displayName + " cannot be placed from the palette: " + made.refused);
            return false;
        }
        std::string id;
        if (!state_.run([&] { id = core::addComponent(doc, made.component); })) return false;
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
        std::optional<PartInsertChoice> choice;
        if (askInsert) {
            choice = askInsert(part.name);
        } else {
            wxDialog d(parent, wxID_ANY, "Insert " + wxString::FromUTF8(part.name));
            auto* sizer = new wxBoxSizer(wxVERTICAL);
            sizer->Add(new wxStaticText(&d, wxID_ANY, "Prefix for its parameters and components (e.g. left.), or empty:"), 0, wxALL, 10);
            auto* text = new wxTextCtrl(&d, wxID_ANY, "");
            sizer->Add(text, 0, wxEXPAND | wxLEFT | wxRIGHT, 10);
            auto* share = new wxCheckBox(&d, wxID_ANY, "Share the face's parameters: the prefix goes on its components only (both eyes on one eye.open)");
            sizer->Add(share, 0, wxALL, 10);
            sizer->Add(d.CreateButtonSizer(wxOK | wxCANCEL), 0, wxEXPAND | wxALL, 10);
            d.SetSizerAndFit(sizer);
            text->SetFocus();
            if (d.ShowModal() == wxID_OK) choice = PartInsertChoice{text->GetValue().utf8_string(), share->GetValue()};
        }
        if (!choice) return false;
        core::InsertOptions o;
        o.at = p;
        o.prefix = choice->prefix;
        o.shareParameters = choice->shareParameters;
        std::string id;
        if (!state_.run([&] { id = core::insertPart(doc, part, o, state_.registry()); })) return false;
        state_.selection().set({id});
        state_.changed(Change::Selection);
        return true;
    }
    return false;
}

} // namespace chartoon::studio
