// `chanfrac`: every command; campaigns on local threads (an MPI launch is handed to chanfrac-mpi-campaign).
#include <CLI/CLI.hpp>

#include <string>

#include "campaign/runner.hpp"
#include "chanfrac_version.hpp"
#include "cli/campaign_command.hpp"
#include "commands.hpp"
#include "program.hpp"

namespace chanfrac::cli {

void setup_program(CLI::App& app) {
  app.name("chanfrac");
  app.description("chanfrac: design channel-fracturing treatments (optimal time ratio tau = t_p/t_f)");
  app.set_version_flag("--version",
                       std::string("chanfrac ") + chanfrac::version + " (" + chanfrac::git_commit + ")");
  app.require_subcommand(1);
  setup_design(app);
  setup_wells(app);
  setup_conductivity(app);
  setup_table(app);
  setup_report(app);
  setup_campaign(app, CampaignBackend{.run = campaign::run_local, .hand_mpi_launch_over = true});
  setup_dem(app);
  setup_completion(app);
  app.footer(
      "Examples:\n"
      "  chanfrac design wells.csv                       (the table: --table, $CHANFRAC_TABLE, the "
      "install's\n"
      "                                                   share/chanfrac/tables, the source tree's "
      "data/tables)\n"
      "  chanfrac design - --format csv < wells.csv\n"
      "  chanfrac conductivity --porosity 0.35 --aperture-mm 4 --mesh 20/40 --tau 0.75\n"
      "  chanfrac table info default.h5\n"
      "  chanfrac campaign run data/plans/ci.toml --jobs 2\n"
      "  chanfrac COMMAND --help                          (options and examples of each command)");
}

}  // namespace chanfrac::cli
