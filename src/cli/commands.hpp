#pragma once
// Every subcommand registers itself on the root app: an options struct, setup_x and run_x in its own
// file (cmd_x.cpp). main.cpp only wires them and maps exceptions to exit codes.
#include <string>

namespace CLI {
class App;
}

namespace chanfrac::cli {

void setup_conductivity(CLI::App& app);
void setup_table(CLI::App& app);
void setup_design(CLI::App& app);
/// `chanfrac wells template` (file cmd_wells.cpp).
void setup_wells(CLI::App& app);
/// `chanfrac campaign ...` is set up by setup_campaign in campaign_command.hpp (it takes its runner).
void setup_report(CLI::App& app);
void setup_dem(CLI::App& app);
/// `chanfrac completion bash|commands`: the bash completion script and the command list, generated from
/// the command tree `app` (file cmd_completion.cpp).
void setup_completion(CLI::App& app);
/// `chanfrac dem cell`: registered on the `dem` subcommand by setup_dem (file cmd_dem_cell.cpp).
void setup_dem_cell(CLI::App& dem);
/// `chanfrac dem triaxial` and `chanfrac dem calibrate-rock` (file cmd_dem_triaxial.cpp).
void setup_dem_triaxial(CLI::App& dem);
/// `chanfrac dem pillar` (file cmd_dem_pillar.cpp).
void setup_dem_pillar(CLI::App& dem);
void setup_dem_calibrate_proppant(CLI::App& dem);
void setup_dem_profile_figure(CLI::App& dem);
/// `chanfrac dem stages-figure` (file cmd_dem_stages_figure.cpp).
void setup_dem_stages_figure(CLI::App& dem);

/// Thrown by a command for a user error: main prints the message and exits with `code`.
struct UserError {
  std::string message;
  int code = 2;
};

}  // namespace chanfrac::cli
