// placeholder: implemented by its issue
#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace chanfrac::cli {
void setup_dem(CLI::App& app) { app.add_subcommand("dem", "(not built yet)"); }
}  // namespace chanfrac::cli
