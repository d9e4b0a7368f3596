// placeholder: implemented by its issue
#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace chanfrac::cli {
void setup_design(CLI::App& app) { app.add_subcommand("design", "(not built yet)"); }
}  // namespace chanfrac::cli
