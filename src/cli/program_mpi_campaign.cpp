// `chanfrac-mpi-campaign PLAN`: `chanfrac campaign run` across MPI ranks (mpirun, srun). The only
// executable that links MPI, so that chanfrac's design, tables and reports need no MPI runtime.
#include <CLI/CLI.hpp>

#include <string>

#include "campaign/mpi_runner.hpp"
#include "chanfrac_version.hpp"
#include "cli/campaign_command.hpp"
#include "program.hpp"

namespace chanfrac::cli {

void setup_program(CLI::App& app) {
  app.name("chanfrac-mpi-campaign");
  app.description(
      "chanfrac-mpi-campaign: run a chanfrac campaign plan across MPI ranks (mpirun, srun); rank 0 "
      "assembles the table. Options and store are those of `chanfrac campaign run`; `chanfrac campaign "
      "status PLAN` shows progress.");
  app.set_version_flag("--version", std::string("chanfrac-mpi-campaign ") + chanfrac::version + " (" +
                                        chanfrac::git_commit + ")");
  setup_campaign_run(app,
                     CampaignBackend{.run = campaign::mpi::run_campaign_mpi, .hand_mpi_launch_over = false});
}

}  // namespace chanfrac::cli
