#pragma once
// What main.cpp runs. main.cpp is the entry point of two executables and each links its own definition:
// program_chanfrac.cpp (`chanfrac`, every command, no MPI) and program_mpi_campaign.cpp
// (`chanfrac-mpi-campaign`, the campaign runner across MPI ranks; the only executable linking MPI).
namespace CLI {
class App;
}

namespace chanfrac::cli {

/// Name and describe the program, set its --version and register its commands (with their examples).
void setup_program(CLI::App& app);

}  // namespace chanfrac::cli
