// chartoon: the command-line face renderer and file tool.
#include "cli_support.hpp"
#include "commands.hpp"

#include <chartoon/error.hpp>
#include <chartoon/output_file.hpp>

#include <new>

#include <iostream>
#include <utility>
#include <vector>

int main(int argc, char** argv) {
    using namespace chartoon::cli;
    chartoon::installSignalCleanup(); // Ctrl-C during an export leaves no temporary file
    CLI::App app{"chartoon — render, pose and check CharToon faces"};
    app.set_version_flag("--version", std::string("chartoon ") + CHARTOON_VERSION);
    app.require_subcommand(1, 1);
    app.fallthrough(false);

    std::vector<std::pair<CLI::App*, Action>> commands;
    auto add = [&](Action (*make)(CLI::App&)) {
        std::size_t before = app.get_subcommands({}).size();
        Action a = make(app);
        commands.emplace_back(app.get_subcommands({})[before], std::move(a));
    };
    add(addRenderCommand);
    add(addPoseCommand);
    add(addProfileCommand);
    add(addValidateCommand);
    add(addPluginsCommand);
    add(addFormatsCommand);
    add(addChannelsCommand);
    add(addMapCommand);
    add(addInsertCommand);
    add(addLibraryCommand);
    add(addSampleCommand);
    add(addOpsCommand);
    add(addOpCommand);
    add(addBenchCommand);
    add(addPlayCommand);
    add(addSendCommand);
    add(addExpressCommand);
    add(addExpressionsCommand);
    add(addContactSheetCommand);
    add(addLipsyncCommand);
    add(addExportWebCommand);
    playArgc = argc;
    playArgv = argv;

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version exit 0; every mistake on the command line exits 2, as the
        // commands' own usage errors do (CLI11's codes, 101–120, are its internals).
        return app.exit(e) == 0 ? 0 : 2;
    }
    try {
        for (auto& [cmd, action] : commands)
            if (cmd->parsed()) return action();
    } catch (const chartoon::Error& e) {
        std::cerr << e.what() << "\n";
        return 1;
    } catch (const UserError& e) {
        std::cerr << "chartoon: " << e.what() << "\n";
        return 2;
    } catch (const std::bad_alloc&) {
        std::cerr << "chartoon: not enough memory for this; try a smaller size, fewer frames or fewer threads\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "chartoon: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
