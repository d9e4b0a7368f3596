#!/usr/bin/env bash
# Slurm batch template: run a chanfrac campaign across MPI ranks (one point per rank at a time).
#
#   sbatch tools/slurm/campaign.sbatch                                 # data/plans/default.toml
#   PLAN=data/plans/ci.toml JOBS=1 sbatch --ntasks=4 tools/slurm/campaign.sbatch
#
# Variables (environment, set before sbatch or exported in the job):
#   PLAN      campaign plan, relative to the submit directory   (default data/plans/default.toml)
#   CHANFRAC  path of the chanfrac executable                   (default build/release/src/cli/chanfrac)
#   JOBS      worker threads per rank (--jobs)                  (default 1: one point per rank)
#   EXTRA     extra arguments for `campaign run`, e.g. "--retry-failed" or "--store /scratch/$USER/st"
# The store and the output table (plan keys `store`, `output`) must be on a file system all nodes
# share; each rank writes its finished points there and rank 0 assembles the table at the end.
# Resubmitting the same job resumes: finished points are skipped, a killed job loses only the points
# in flight. `chanfrac campaign status $PLAN` shows progress from a login node at any time.
#
# Cost guide: one point = one channel-cell DEM run through all stress stages; the default plan has
# 3 x 3 x 4 x 9 x 2 = 648 points. Size --ntasks and --time from the wall_seconds recorded in the first
# finished point files (store/<key>.point).
#SBATCH --job-name=chanfrac-campaign
#SBATCH --ntasks=32
#SBATCH --cpus-per-task=1
#SBATCH --time=24:00:00
#SBATCH --output=chanfrac-campaign-%j.out

set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
PLAN=${PLAN:-data/plans/default.toml}
CHANFRAC=${CHANFRAC:-build/release/src/cli/chanfrac}
JOBS=${JOBS:-1}
EXTRA=${EXTRA:-}

export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
echo "chanfrac campaign: plan $PLAN, $SLURM_NTASKS ranks x $JOBS jobs, $(date -u +%FT%TZ)"
"$CHANFRAC" campaign status "$PLAN"
rc=0
# shellcheck disable=SC2086
srun "$CHANFRAC" campaign run "$PLAN" --jobs "$JOBS" $EXTRA || rc=$?
"$CHANFRAC" campaign status "$PLAN"
exit "$rc"   # 0 all points finished, 1 some failed (table written, their nodes masked), 2 bad plan, 3 error
