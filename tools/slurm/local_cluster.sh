#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for real: munged, slurmctld and slurmd configured in a
# temporary directory (nothing under /etc is changed), tools/slurm/campaign.sbatch submitted on a plan
# with 2 tasks, its table compared with a local run's (`chanfrac campaign run --jobs 2`), and the cluster
# stopped at the end (also on failure). Debian packages: slurm-wlm, munge (tools/setup.sh slurm).
#
#   tools/slurm/local_cluster.sh [BIN [PLAN]]    BIN: folder of chanfrac + chanfrac-mpi-campaign
#                                                (default build/release/src/cli), PLAN default data/plans/ci.toml
# Runs as root (slurmd starts the job's tasks; munged needs --force as root). Exit 0 when the job
# succeeded and both tables hold the same numbers. Output: docs/campaign.md, "Slurm".
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
BIN=$(cd "${1:-$here/build/release/src/cli}" && pwd)
PLAN=$(realpath "${2:-$here/data/plans/ci.toml}")
TASKS=${TASKS:-2}
for exe in munged slurmctld slurmd sbatch sinfo; do
  command -v "$exe" >/dev/null || { echo "local_cluster: $exe not found (apt-get install slurm-wlm munge)" >&2; exit 3; }
done
for exe in chanfrac chanfrac-mpi-campaign; do
  [ -x "$BIN/$exe" ] || { echo "local_cluster: $BIN/$exe not found (build it first)" >&2; exit 3; }
done

tmp=$(mktemp -d /tmp/chanfrac-slurm.XXXXXX)
chmod 700 "$tmp"
host=$(hostname -s)
port=$((20000 + RANDOM % 20000))   # away from the standard 6817/6818 and from other sessions
stop() {
  set +e
  for pid in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munged.pid"; do
    [ -s "$pid" ] && kill "$(cat "$pid")" 2>/dev/null
  done
  sleep 1
  echo "local_cluster: stopped the cluster (logs were in $tmp)"
  [ -n "${KEEP:-}" ] || rm -rf "$tmp"
}
trap stop EXIT

# munge: its own key, socket and state in $tmp.
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/work"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge/munge.key"
munged --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge/seed"

cpus=$(nproc)
cat >"$tmp/slurm.conf" <<CONF
ClusterName=chanfrac-local
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=FORCE:$TASKS
CONF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o "%P %D %T %c" | sed 's/^/local_cluster: sinfo: /'
sinfo -h -o %T | grep -q idle || { echo "local_cluster: the node never became idle" >&2; tail "$tmp"/*.log >&2; exit 3; }

# The job: PLAN with TASKS ranks, store and table in $tmp/slurm (EXTRA of the template).
cd "$tmp/work"
t0=$(date +%s)
set +e
PLAN=$PLAN BIN=$BIN JOBS=1 EXTRA="--store $tmp/slurm/store --out $tmp/slurm/table.h5" \
  sbatch --wait --ntasks="$TASKS" --time=30 --output="$tmp/job-%j.out" --chdir="$tmp/work" \
  "$here/tools/slurm/campaign.sbatch"
rc=$?
set -e
echo "local_cluster: sbatch --wait exit $rc after $(($(date +%s) - t0)) s; job output:"
sed 's/^/  | /' "$tmp"/job-*.out
[ "$rc" = 0 ] || exit "$rc"
grep -q "($TASKS MPI ranks)" "$tmp"/job-*.out || { echo "local_cluster: the job did not run on $TASKS MPI ranks" >&2; exit 1; }

# The same plan locally (threads), then the two stores point by point and the two tables.
t0=$(date +%s)
"$BIN/chanfrac" campaign run "$PLAN" --jobs "$TASKS" --store "$tmp/local/store" --out "$tmp/local/table.h5" \
  >"$tmp/local.out" 2>&1 || { cat "$tmp/local.out"; exit 1; }
echo "local_cluster: local run (--jobs $TASKS) $(($(date +%s) - t0)) s"
python3 "$here/tools/slurm/same_points.py" "$tmp/local/store" "$tmp/slurm/store"
same_info() { "$BIN/chanfrac" table info "$1" --format json | grep -v '"created_utc"\|"plan_text"'; }
if diff <(same_info "$tmp/local/table.h5") <(same_info "$tmp/slurm/table.h5") >"$tmp/info.diff"; then
  echo "local_cluster: table info of the Slurm table = the local table's (axes, field ranges, valid nodes)"
else
  echo "local_cluster: the tables differ:" >&2
  cat "$tmp/info.diff" >&2
  exit 1
fi
echo "local_cluster: ok"
