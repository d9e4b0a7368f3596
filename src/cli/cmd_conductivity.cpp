// placeholder: implemented by its issue
#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace chanfrac::cli {
void setup_conductivity(CLI::App& app) { app.add_subcommand("conductivity", "(not built yet)"); }
}  // namespace chanfrac::cli
