#!/usr/bin/env python3
"""Process wall time and CPU time of `chanfrac design WELLS` (start-up, table read, design, output).

  tools/bench_startup.py ROUNDS CHANFRAC [CHANFRAC2 ...]
  e.g. tools/bench_startup.py 21 /tmp/chanfrac-before build/ci/src/cli/chanfrac

Rounds are interleaved (each round runs every binary once, in turn) so that a shared machine's drift
hits every binary alike. Prints per binary the median, min and max of the wall time and the median CPU
time (user + system, of the child: what the process itself costs, whatever else runs) [ms]. Wells:
$WELLS or data/wells/shengli-a11.csv; table: $TABLE or data/tables/default.h5. A benchmark, never a test.
"""
import os
import resource
import statistics
import subprocess
import sys
import time

here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_once(exe, wells, table):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run([exe, "design", wells, "--table", table], stdout=subprocess.DEVNULL, check=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return 1e3 * wall, 1e3 * cpu


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    rounds, exes = int(argv[1]), argv[2:]
    wells = os.environ.get("WELLS", os.path.join(here, "data/wells/shengli-a11.csv"))
    table = os.environ.get("TABLE", os.path.join(here, "data/tables/default.h5"))
    wall = {e: [] for e in exes}
    cpu = {e: [] for e in exes}
    for _ in range(rounds):
        for e in exes:
            w, c = run_once(e, wells, table)
            wall[e].append(w)
            cpu[e].append(c)
    print(f"load average before/after: see `uptime`; {rounds} interleaved rounds, {os.path.basename(wells)}")
    for e in exes:
        print(f"{e:<45} wall median {statistics.median(wall[e]):6.1f} ms (min {min(wall[e]):.1f}, "
              f"max {max(wall[e]):.1f}); CPU median {statistics.median(cpu[e]):5.1f} ms")


if __name__ == "__main__":
    main(sys.argv)
