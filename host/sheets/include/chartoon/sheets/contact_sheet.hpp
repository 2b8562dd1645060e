// A contact sheet: faces in rows, expressions in columns, each face posed at the apex of each
// expression, so that a repertoire can be looked at as a whole (docs/repertoire.md).
#pragma once

#include <chartoon/cairo_renderer.hpp>
#include <chartoon/expression.hpp>
#include <chartoon/face.hpp>
#include <chartoon/parameter.hpp>

#include <string>
#include <vector>

namespace chartoon::sheets {

struct SheetRow {
    std::string label; // "eyes-round"
    const Face* face = nullptr;
};

struct SheetColumn {
    std::string label;                  // "happiness"; the neutral column has no expression
    const Expression* expression = nullptr;
};

struct SheetOptions {
    int cellWidth = 200, cellHeight = 150;
    double intensity = 1;
    // Row and column names, and under a cell what the face lacks of the expression. Off for
    // goldens, whose pixels should not depend on the fonts installed.
    bool labels = true;
};

// The face's values at the apex of the expression at the intensity (every part of the face it
// fits; the rest at the neutral). `missing` gets the prefixed ids it lacks.
ParameterValues valuesAtApex(const Face& face, const Expression& x, double intensity, std::vector<std::string>* missing = nullptr);

// Draws the sheet. A cell whose expression fits no part of the face is grey.
RasterCanvas drawContactSheet(const std::vector<SheetRow>& rows, const std::vector<SheetColumn>& columns, const SheetOptions& options = {});

} // namespace chartoon::sheets
