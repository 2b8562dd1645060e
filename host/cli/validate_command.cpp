#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/error.hpp>
#include <chartoon/face_io.hpp>
#include <chartoon/part.hpp>

#include <iostream>
#include <memory>

namespace chartoon::cli {

Action addValidateCommand(CLI::App& app) {
    auto files = std::make_shared<std::vector<std::string>>();
    CLI::App* cmd = app.add_subcommand(
        "validate", "Check CharToon files (.ctface, .ctprofile, .ctpart); prints file:line: message for each problem, exit 1 if any");
    cmd->add_option("FILE", *files, "Files to check")->required();
    return [files] {
        int bad = 0;
        for (const auto& f : *files) {
            std::filesystem::path p(f);
            try {
                std::error_code ec;
                if (!std::filesystem::is_regular_file(p, ec)) throw Error("no such file", f);
                std::string ext = p.extension().string();
                if (ext == ".ctface") loadFace(p, registry());
                else if (ext == ".ctprofile") loadProfile(p);
                else if (ext == ".ctpart") loadPart(p, registry());
                else throw Error("unknown kind of file '" + ext + "' (expected .ctface, .ctprofile or .ctpart)", f);
                std::cout << f << ": ok\n";
            } catch (const Error& e) {
                std::cerr << e.what() << "\n";
                ++bad;
            }
        }
        return bad ? 1 : 0;
    };
}

} // namespace chartoon::cli
