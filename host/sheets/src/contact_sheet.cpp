#include <chartoon/sheets/contact_sheet.hpp>

#include <chartoon/core/express.hpp>
#include <chartoon/error.hpp>
#include <chartoon/pose.hpp>
#include <chartoon/renderer.hpp>

#include <cairo.h>

#include <algorithm>

namespace chartoon::sheets {

ParameterValues valuesAtApex(const Face& face, const Expression& x, double intensity, std::vector<std::string>* missing) {
    ParameterValues values(face.profile);
    const Animation a = core::express({{&x, 0, intensity, -1, "", ""}}, face.profile, {});
    // The apex starts when the onset ends: the full expression, whatever its length.
    for (const auto& c : a.channels) values.set(c.parameter, c.valueAt(x.envelope.onset, face.profile.find(c.parameter)->neutral));
    if (missing)
        for (const auto& prefix : core::fittingPrefixes(x, face.profile))
            for (const auto& m : core::missingTargets(x, face.profile, prefix)) missing->push_back(prefix + m);
    return values;
}

namespace {

void text(cairo_t* cr, const std::string& s, double x, double y, double size, bool bold, double grey, bool centre) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    cairo_set_source_rgb(cr, grey, grey, grey);
    cairo_move_to(cr, centre ? x - e.width / 2 - e.x_bearing : x, y);
    cairo_show_text(cr, s.c_str());
}

} // namespace

RasterCanvas drawContactSheet(const std::vector<SheetRow>& rows, const std::vector<SheetColumn>& columns, const SheetOptions& o) {
    if (rows.empty() || columns.empty()) throw Error("a contact sheet needs at least one face and one column");
    if (o.cellWidth < 16 || o.cellHeight < 16 || o.cellWidth > 4096 || o.cellHeight > 4096) throw Error("a contact sheet's cells are 16 to 4096 pixels a side");
    const int left = o.labels ? 150 : 0, top = o.labels ? 30 : 0, gap = 2;
    // At most 16384 pixels a side, as any image CharToon writes.
    const double wide = left + static_cast<double>(columns.size()) * (o.cellWidth + gap), high = top + static_cast<double>(rows.size()) * (o.cellHeight + gap);
    if (wide > 16384 || high > 16384)
        throw Error("a contact sheet of " + std::to_string(rows.size()) + " rows and " + std::to_string(columns.size()) +
                    " columns at this cell size is over 16384 pixels a side: fewer faces or expressions, or smaller cells (--cell)");
    const int w = static_cast<int>(wide), h = static_cast<int>(high);
    RasterCanvas sheet(w, h);
    sheet.clear(Colour{255, 255, 255, 255});
    cairo_t* cr = cairo_create(sheet.surface());
    RasterCanvas cell(o.cellWidth, o.cellHeight);
    for (std::size_t c = 0; c < columns.size() && o.labels; ++c)
        text(cr, columns[c].label, left + static_cast<double>(c) * (o.cellWidth + gap) + o.cellWidth / 2.0, 20, 14, true, 0.15, true);
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const Face& face = *rows[r].face;
        const double y = top + static_cast<double>(r) * (o.cellHeight + gap);
        if (o.labels) text(cr, rows[r].label, 8, y + o.cellHeight / 2.0 + 5, 13, true, 0.15, false);
        const Affine view = fitTransform(face.width, face.height, o.cellWidth, o.cellHeight);
        for (std::size_t c = 0; c < columns.size(); ++c) {
            const double x = left + static_cast<double>(c) * (o.cellWidth + gap);
            const Expression* ex = columns[c].expression;
            std::vector<std::string> missing;
            if (ex && core::fittingPrefixes(*ex, face.profile).empty()) {
                cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
                cairo_rectangle(cr, x, y, o.cellWidth, o.cellHeight);
                cairo_fill(cr);
                if (o.labels) text(cr, "does not fit", x + o.cellWidth / 2.0, y + o.cellHeight / 2.0, 12, false, 0.4, true);
                continue;
            }
            const ParameterValues values = ex ? valuesAtApex(face, *ex, o.intensity, &missing) : ParameterValues(face.profile);
            renderPose(pose(face, values), cell, view, face.background);
            cairo_set_source_surface(cr, cell.surface(), x, y);
            cairo_paint(cr);
            if (o.labels && !missing.empty()) {
                std::string s = "without";
                for (const auto& m : missing) s += " " + m;
                text(cr, s, x + 4, y + o.cellHeight - 6, 10, false, 0.3, false);
            }
        }
    }
    cairo_destroy(cr);
    sheet.markDirty();
    return sheet;
}

} // namespace chartoon::sheets
