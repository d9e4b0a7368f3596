// `chanfrac dem ...`: the DEM scenarios, one file per subcommand (cmd_dem_<name>.cpp). This file only
// creates the `dem` group and asks each scenario file to register itself on it.
#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace chanfrac::cli {
void setup_dem(CLI::App& app) {
  auto* dem = app.add_subcommand(
      "dem",
      "Run one DEM scenario from a config file (channel cell, rock "
      "calibration, pillar compression, proppant calibration); CSV/JSON out, VTK on request");
  dem->require_subcommand(1);
  dem->footer(
      "Examples:\n  chanfrac dem cell data/dem/cell-ci.toml --out /tmp/cell\n  chanfrac dem pillar "
      "data/dem/pillar-ci.toml");
  setup_dem_cell(*dem);
  setup_dem_triaxial(*dem);
  setup_dem_pillar(*dem);
  setup_dem_calibrate_proppant(*dem);
  setup_dem_profile_figure(*dem);
  setup_dem_stages_figure(*dem);
}
}  // namespace chanfrac::cli
