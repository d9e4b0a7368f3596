#pragma once
// Walking the command tree that the setup_x functions built: the commands and option names of each level,
// for did-you-mean messages (main.cpp) and the generated bash completion and man page (cmd_completion.cpp).
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace chanfrac::cli {

/// The named subcommands of `app` (option groups, which CLI11 keeps as unnamed subcommands, are not).
std::vector<CLI::App*> commands_of(CLI::App& app);
std::vector<std::string> command_names(CLI::App& app);

/// Every option name `app` accepts ("--table", "-j"), including those in its option groups.
std::vector<std::string> option_names(CLI::App& app);

/// The command path of every command below `app`, depth first: {"campaign", "campaign run", ...}.
std::vector<std::string> command_paths(CLI::App& app);

}  // namespace chanfrac::cli
