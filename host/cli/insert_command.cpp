#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/core/document.hpp>
#include <chartoon/core/part_library.hpp>
#include <chartoon/core/parts.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/part.hpp>
#include <chartoon/xml.hpp>

#include <iostream>
#include <memory>

namespace chartoon::cli {
namespace {

struct InsertArgs {
    std::string face, part, at, flip, prefix, id, layer = "fg0", output;
    double scale = 1;
    bool share = false;
};

Point parsePoint(const std::string& text) {
    auto comma = text.find(',');
    auto x = comma == std::string::npos ? std::nullopt : parseNumber(std::string_view(text).substr(0, comma));
    auto y = comma == std::string::npos ? std::nullopt : parseNumber(std::string_view(text).substr(comma + 1));
    if (!x || !y) throw UserError("--at takes X,Y in drawing units, like 145,250, not '" + text + "'");
    return {*x, *y};
}

// A file, or the name of a part in the library.
Part findPart(const std::string& what) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(what, ec)) return loadPart(what, registry());
    core::PartLibrary lib = core::PartLibrary::standard();
    lib.scan(registry());
    if (const core::LibraryEntry* e = lib.find(what)) return loadPart(e->file, registry());
    throw UserError("no part file or library part named '" + what + "' (`chartoon library` lists them)");
}

int run(const InsertArgs& a) {
    core::InsertOptions o;
    o.at = parsePoint(a.at);
    o.scale = a.scale;
    if (!a.flip.empty()) {
        if (a.flip != "h" && a.flip != "v") throw UserError("--flip takes h (left-right) or v (upside down), not '" + a.flip + "'");
        o.flip = a.flip[0];
    }
    o.prefix = a.prefix;
    o.shareParameters = a.share;
    o.id = a.id;
    auto layer = Layer::parse(a.layer);
    if (!layer) throw UserError("--layer takes fg0–fg9 or bg0–bg9, not '" + a.layer + "'");
    o.layer = *layer;
    core::Document doc = core::Document::open(a.face, registry());
    Part part = findPart(a.part);
    std::string id = core::insertPart(doc, part, o, registry());
    doc.saveAs(a.output);
    std::cout << "inserted " << part.name << " as " << id << "; wrote " << a.output << "\n";
    return 0;
}

} // namespace

Action addInsertCommand(CLI::App& app) {
    auto a = std::make_shared<InsertArgs>();
    CLI::App* cmd = app.add_subcommand("insert", "Insert a part (a .ctpart file or a library part's name) into a face as a composite");
    cmd->add_option("FACE", a->face, "The .ctface to insert into")->required()->check(CLI::ExistingFile);
    cmd->add_option("PART", a->part, "A .ctpart file, or the name of a part in the library")->required();
    cmd->add_option("--at", a->at, "Where the part's origin goes, X,Y in drawing units")->required()->type_name("X,Y");
    cmd->add_option("--scale", a->scale, "Uniform scale (default 1)")->check(CLI::PositiveNumber);
    cmd->add_option("--flip", a->flip, "Mirror it: h (left-right) or v (upside down)")->type_name("h|v");
    cmd->add_option("--prefix", a->prefix, "Prefix for its parameter and component ids, e.g. left.")->type_name("P");
    cmd->add_option("--id", a->id, "Id of the new composite (default: prefix + part name)");
    cmd->add_flag("--share-parameters", a->share, "The prefix goes on its components only: its parameters keep their ids and are shared with the face's (both eyes on one eye.open)");
    cmd->add_option("--layer", a->layer, "Layer of the new composite (default fg0)");
    cmd->add_option("-o,--output", a->output, "The face to write (may be FACE itself)")->required()->type_name("OUT");
    return [a] { return run(*a); };
}

Action addLibraryCommand(CLI::App& app) {
    app.add_subcommand("library", "List the parts of the library: bundled features, CHARTOON_LIBRARY_PATH and the user's folder");
    return [] {
        core::PartLibrary lib = core::PartLibrary::standard();
        lib.scan(registry());
        for (const auto& e : lib.entries())
            std::cout << e.name << (e.user ? "  (user)" : "") << "  " << e.file.string() << "\n"
                      << (e.description.empty() ? "" : "    " + e.description + "\n");
        std::cout << "User folder: " << lib.userFolder().string() << "\n";
        for (const auto& p : lib.problems()) std::cerr << p.message << "\n";
        return lib.problems().empty() ? 0 : 1;
    };
}

} // namespace chartoon::cli
