// chartoon contact-sheet FACE… -x EXPRESSION… -o OUT.png: each face posed at the apex of each
// expression, faces in rows and expressions in columns (docs/repertoire.md).
#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/core/express.hpp>
#include <chartoon/error.hpp>
#include <chartoon/expression.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/part.hpp>
#include <chartoon/sheets/contact_sheet.hpp>

#include <algorithm>
#include <iostream>
#include <memory>

namespace chartoon::cli {

namespace fs = std::filesystem;

Action addContactSheetCommand(CLI::App& app) {
    struct Args {
        std::vector<std::string> faces, expressions;
        std::string output, cell = "200x150";
        double intensity = 1;
        bool noNeutral = false, noLabels = false;
    };
    auto a = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand("contact-sheet", "Draw faces (rows) at the apex of expressions (columns) into one PNG, to look at a repertoire");
    cmd->add_option("FACE", a->faces, "Faces (.ctface) or parts (.ctpart, drawn alone), one row each")->required()->check(CLI::ExistingFile);
    cmd->add_option("-x,--expressions", a->expressions, "Expressions (.ctexpr), or folders of them (and their subfolders, in path order), one column each, in the order given")->required();
    cmd->add_option("-o,--output", a->output, "The PNG to write")->required();
    cmd->add_option("--cell", a->cell, "Size of a cell in pixels (default 200x150)")->type_name("WxH");
    cmd->add_option("--intensity", a->intensity, "0 to 1 (default 1)");
    cmd->add_flag("--no-neutral", a->noNeutral, "Leave out the first column, the faces at rest");
    cmd->add_flag("--no-labels", a->noLabels, "No names and notes: only the pictures");
    return [a] {
        if (fs::path(a->output).extension() != ".png") throw UserError("contact-sheet writes a .png, not '" + a->output + "'");
        if (!(a->intensity >= 0 && a->intensity <= 1)) throw UserError("--intensity is from 0 to 1");
        const auto [cw, ch] = parseSize(a->cell, "--cell", 16, 4096);
        std::vector<fs::path> files;
        for (const auto& e : a->expressions) {
            std::error_code ec;
            if (fs::is_directory(e, ec)) {
                std::vector<fs::path> in;
                for (const auto& d : fs::recursive_directory_iterator(e, ec))
                    if (d.path().extension() == ".ctexpr") in.push_back(d.path());
                std::sort(in.begin(), in.end());
                if (in.empty()) throw UserError("no .ctexpr in " + e);
                files.insert(files.end(), in.begin(), in.end());
            } else if (fs::is_regular_file(e, ec)) {
                files.push_back(e);
            } else {
                throw UserError("no expression or folder " + e);
            }
        }
        std::vector<Expression> xs;
        xs.reserve(files.size());
        for (const auto& f : files) xs.push_back(loadExpression(f));
        std::vector<Face> faces;
        faces.reserve(a->faces.size());
        for (const auto& f : a->faces)
            faces.push_back(fs::path(f).extension() == ".ctpart" ? partAsFace(loadPart(f, registry())) : loadFaceWarning(f));

        std::vector<sheets::SheetRow> rows;
        for (std::size_t i = 0; i < faces.size(); ++i) rows.push_back({fs::path(a->faces[i]).stem().string(), &faces[i]});
        std::vector<sheets::SheetColumn> columns;
        if (!a->noNeutral) columns.push_back({"neutral", nullptr});
        // Columns of several features are named with their feature: "brow anger", "eye anger".
        bool features = false;
        for (const auto& x : xs) features = features || x.feature != xs.front().feature;
        for (const auto& x : xs) columns.push_back({features && !x.feature.empty() ? x.feature + " " + x.name : x.name, &x});
        sheets::SheetOptions o;
        o.cellWidth = cw;
        o.cellHeight = ch;
        o.intensity = a->intensity;
        o.labels = !a->noLabels;
        // What does not fit, or fits only in part, is said here as well as drawn.
        for (const auto& r : rows)
            for (const auto& x : xs) {
                const auto prefixes = core::fittingPrefixes(x, r.face->profile);
                std::size_t missing = 0;
                for (const auto& p : prefixes) missing += core::missingTargets(x, r.face->profile, p).size();
                if (prefixes.empty())
                    std::cerr << "chartoon: note: '" << x.name << "'" << (x.feature.empty() ? "" : " (" + x.feature + ")") << " does not fit " << r.label << "\n";
                else if (missing > 0)
                    std::cerr << "chartoon: note: '" << x.name << "'" << (x.feature.empty() ? "" : " (" + x.feature + ")") << " on " << r.label
                              << ": the face lacks " << missing << " of its parameters\n";
            }
        const RasterCanvas sheet = sheets::drawContactSheet(rows, columns, o);
        sheet.writePng(a->output);
        std::cout << "wrote " << a->output << " (" << sheet.width() << "x" << sheet.height() << ": " << rows.size() << " rows, " << columns.size()
                  << " columns)\n";
        return 0;
    };
}

} // namespace chartoon::cli
