#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/face_io.hpp>
#include <chartoon/part.hpp>

#include <iostream>
#include <memory>

namespace chartoon::cli {

Action addProfileCommand(CLI::App& app) {
    struct Options {
        std::string face, output;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("profile", "Write the profile (the parameter list) of a face or a part as a .ctprofile");
    cmd->add_option("FACE", o->face, "The .ctface (or .ctpart) file")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", o->output, "The .ctprofile to write (default: standard output)")->type_name("FILE");
    return [o] {
        // A part has a profile too: the parameters its control mechanism brings into a face.
        Profile profile;
        std::string name;
        if (std::filesystem::path(o->face).extension() == ".ctpart") {
            Part part = loadPart(o->face, registry());
            profile = part.parameters;
            name = part.name;
        } else {
            Face face = loadFaceWarning(o->face);
            profile = face.profile;
            name = face.name;
        }
        if (o->output.empty()) {
            std::cout << writeXmlText(profileToXml(profile, name));
        } else {
            saveProfile(profile, name, o->output);
            std::cout << "wrote " << o->output << " (" << profile.size() << " parameters)\n";
        }
        return 0;
    };
}

} // namespace chartoon::cli
