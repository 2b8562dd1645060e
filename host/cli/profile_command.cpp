#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/face_io.hpp>

#include <iostream>
#include <memory>

namespace chartoon::cli {

Action addProfileCommand(CLI::App& app) {
    struct Options {
        std::string face, output;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("profile", "Write the profile (the parameter list) of a face as a .ctprofile");
    cmd->add_option("FACE", o->face, "The .ctface file")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", o->output, "The .ctprofile to write (default: standard output)")->type_name("FILE");
    return [o] {
        Face face = loadFaceWarning(o->face);
        if (o->output.empty()) {
            std::cout << writeXmlText(profileToXml(face.profile, face.name));
        } else {
            saveProfile(face.profile, face.name, o->output);
            std::cout << "wrote " << o->output << " (" << face.profile.size() << " parameters)\n";
        }
        return 0;
    };
}

} // namespace chartoon::cli
