// The subcommands of `chartoon`: each adds itself to the app and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace chartoon::cli {

// Returns the action to run when the subcommand was chosen; it returns the exit status.
using Action = std::function<int()>;

Action addRenderCommand(CLI::App& app);
Action addPoseCommand(CLI::App& app);
Action addProfileCommand(CLI::App& app);
Action addValidateCommand(CLI::App& app);
Action addPluginsCommand(CLI::App& app);
Action addFormatsCommand(CLI::App& app);
Action addChannelsCommand(CLI::App& app);
Action addMapCommand(CLI::App& app);
Action addInsertCommand(CLI::App& app);
Action addLibraryCommand(CLI::App& app);
Action addSampleCommand(CLI::App& app);
Action addOpsCommand(CLI::App& app);
Action addOpCommand(CLI::App& app);
Action addBenchCommand(CLI::App& app);
Action addPlayCommand(CLI::App& app);
Action addSendCommand(CLI::App& app);
Action addExpressCommand(CLI::App& app);
Action addExpressionsCommand(CLI::App& app);
Action addContactSheetCommand(CLI::App& app);
Action addLipsyncCommand(CLI::App& app);
Action addExportWebCommand(CLI::App& app);

// The command line, for `play` to hand on to the player window.
extern int playArgc;
extern char** playArgv;

} // namespace chartoon::cli
