// placeholder: implemented by its issue
#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace chanfrac::cli {
void setup_report(CLI::App& app) { app.add_subcommand("report", "(not built yet)"); }
}  // namespace chanfrac::cli
