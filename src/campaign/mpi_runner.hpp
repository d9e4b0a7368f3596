#pragma once
// The distributed campaign (DESIGN.md §8) over MPI ranks (OpenMPI's mpirun, Slurm's srun): library
// campaign_mpi, built with CHANFRAC_WITH_MPI and linked only by chanfrac-mpi-campaign (and test drivers).
// It uses the local pieces of runner.hpp (pending points, thread pool, assembly); nothing calls back. The
// only file that includes MPI is mpi_runner.cpp; this header is MPI-free.
//
// Scheme: rank 0 removes stale temporaries and decides which points are pending (one scan of the store),
// broadcasts their indices, and every rank takes the pending points i with i mod size == rank (static
// round-robin over the plan's order, which interleaves seeds and τ so the load evens out) and runs them
// on its own thread pool (RunOptions::jobs threads, no MPI calls inside). Each rank writes its own point
// files into the shared store directory. After a barrier, rank 0 assembles the table from the store.
// A store I/O error on any rank aborts the whole job (MPI_Abort) so no rank waits forever.
#include "campaign/runner.hpp"

namespace chanfrac::campaign::mpi {

/// Initialise MPI (MPI_THREAD_FUNNELED), run the campaign across the ranks, finalise. With a world of
/// one rank it runs locally. RunSummary counts cover all ranks; root is true on rank 0 only, which also
/// holds the assembly.
RunSummary run_campaign_mpi(const Plan& plan, const PointRunner& runner, const RunOptions& options);

}  // namespace chanfrac::campaign::mpi
