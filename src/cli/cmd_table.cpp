// placeholder: implemented by its issue
#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace chanfrac::cli {
void setup_table(CLI::App& app) { app.add_subcommand("table", "(not built yet)"); }
}  // namespace chanfrac::cli
