// placeholder: implemented by its issue
#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace chanfrac::cli {
void setup_campaign(CLI::App& app) { app.add_subcommand("campaign", "(not built yet)"); }
}  // namespace chanfrac::cli
