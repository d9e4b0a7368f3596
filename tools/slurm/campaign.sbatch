#!/usr/bin/env bash
# Slurm batch template: run a chanfrac campaign across MPI ranks (chanfrac-mpi-campaign, one point per
# rank at a time). Run for real on a one-node cluster by tools/slurm/local_cluster.sh (docs/campaign.md).
#
#   sbatch tools/slurm/campaign.sbatch                                 # data/plans/default.toml
#   PLAN=data/plans/ci.toml JOBS=1 sbatch --ntasks=4 tools/slurm/campaign.sbatch
#
# Variables (environment, set before sbatch or exported in the job):
#   PLAN      campaign plan, relative to the submit directory   (default data/plans/default.toml)
#   BIN       folder of chanfrac and chanfrac-mpi-campaign      (default build/release/src/cli; an install: P/bin)
#   JOBS      worker threads per rank (--jobs)                  (default 1: one point per rank)
#   SRUN_MPI  srun's --mpi plugin (OpenMPI 4 on Debian: pmix)   (default pmix; "" leaves the cluster's default)
#   EXTRA     extra arguments for the run, e.g. "--retry-failed" or "--store /scratch/$USER/st --out t.h5"
# The store and the output table (plan keys `store`, `output`) must be on a file system all nodes
# share; each rank writes its finished points there and rank 0 assembles the table at the end.
# Resubmitting the same job resumes: finished points are skipped, a killed job loses only the points
# in flight. `chanfrac campaign status $PLAN` shows progress from a login node at any time.
#
# Cost guide: one point = one channel-cell DEM run through all stress stages; the default plan has
# 3 x 3 x 4 x 9 x 2 = 648 points. Size --ntasks and --time from the wall_seconds recorded in the first
# finished point files (store/<key>.point), or from `chanfrac campaign status` once a few are stored.
#SBATCH --job-name=chanfrac-campaign
#SBATCH --ntasks=32
#SBATCH --cpus-per-task=1
#SBATCH --time=24:00:00
#SBATCH --output=chanfrac-campaign-%j.out

set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
PLAN=${PLAN:-data/plans/default.toml}
BIN=${BIN:-build/release/src/cli}
JOBS=${JOBS:-1}
SRUN_MPI=${SRUN_MPI-pmix}
EXTRA=${EXTRA:-}
# `status` reads the same store as the run: --store in EXTRA applies to it too.
store=()
read -r -a extra <<<"$EXTRA"
for ((i = 0; i + 1 < ${#extra[@]}; i++)); do
  [ "${extra[i]}" = --store ] && store=(--store "${extra[i + 1]}")
done

export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
echo "chanfrac campaign: plan $PLAN, ${SLURM_NTASKS:-1} ranks x $JOBS jobs, $(date -u +%FT%TZ)"
"$BIN/chanfrac" campaign status "$PLAN" "${store[@]}" || true   # exit 2 before the first run: no store yet
rc=0
srun ${SRUN_MPI:+--mpi=$SRUN_MPI} "$BIN/chanfrac-mpi-campaign" "$PLAN" --jobs "$JOBS" "${extra[@]}" || rc=$?
"$BIN/chanfrac" campaign status "$PLAN" "${store[@]}" || true
echo "chanfrac campaign: exit $rc, $(date -u +%FT%TZ)"
exit "$rc"   # 0 all points finished, 1 some failed (table written, their nodes masked), 2 bad plan, 3 error
