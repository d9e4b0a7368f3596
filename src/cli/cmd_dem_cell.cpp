// placeholder: implemented by its issue
#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace chanfrac::cli {
void setup_dem_cell(CLI::App& dem) { dem.add_subcommand("cell", "(not built yet)"); }
}  // namespace chanfrac::cli
