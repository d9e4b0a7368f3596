#pragma once
// `campaign run` in both executables. chanfrac runs a plan on local threads and hands an mpirun/srun
// launch over to chanfrac-mpi-campaign (exec, same process, same arguments), so that chanfrac itself never
// links MPI; chanfrac-mpi-campaign runs it across the ranks (campaign/mpi_runner.hpp).
#include <functional>
#include <string>
#include <vector>

#include "campaign/runner.hpp"

namespace CLI {
class App;
}

namespace chanfrac::cli {

struct CampaignBackend {
  /// Runs the points and assembles the table: campaign::run_local or mpi::run_campaign_mpi.
  std::function<campaign::RunSummary(const campaign::Plan&, const campaign::PointRunner&,
                                     const campaign::RunOptions&)>
      run;
  /// chanfrac: a launch of several ranks (campaign::launch_world_size() > 1) execs chanfrac-mpi-campaign.
  bool hand_mpi_launch_over = false;
};

/// `chanfrac campaign run|status|assemble|list` (cmd_campaign.cpp).
void setup_campaign(CLI::App& app, const CampaignBackend& backend);

/// The options, examples and callback of `campaign run`, on `cmd` (chanfrac-mpi-campaign's root).
void setup_campaign_run(CLI::App& cmd, const CampaignBackend& backend);

/// chanfrac-mpi-campaign beside this executable (bin/ of an install, src/cli/ of a build tree).
std::string mpi_campaign_executable();

/// Replaces this process with chanfrac-mpi-campaign `args` (environment kept, so the MPI launch's rank
/// variables reach it). Throws std::runtime_error when it is missing or cannot be run; never returns.
[[noreturn]] void exec_mpi_campaign(const std::vector<std::string>& args);

}  // namespace chanfrac::cli
