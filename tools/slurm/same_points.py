#!/usr/bin/env python3
"""Check that two campaign stores hold the same points with the same numbers.

  tools/slurm/same_points.py STORE_A STORE_B

Every point file (<key>.point) of either store must be in both, with status ok in both and the same
spec hash, actual tau, initial bonds and stage rows, digit for digit; only what describes the run (host,
finish time, build, wall seconds, plan name, checksum line) may differ. The table is assembled from these
files alone, so equal stores give equal tables. Exit 0 when equal, 1 otherwise. Standard library only.
"""
import os
import sys

RUN_ONLY = ("host", "finished_utc", "build", "wall_seconds", "plan", "end")


def numbers(path):
    out = []
    for line in open(path).read().splitlines():
        word = line.split(" ", 1)[0]
        if word not in RUN_ONLY:
            out.append(line)
    return out


def main(a, b):
    pa = {f for f in os.listdir(a) if f.endswith(".point")}
    pb = {f for f in os.listdir(b) if f.endswith(".point")}
    bad = sorted(pa ^ pb)
    for f in sorted(pa & pb):
        ta, tb = numbers(os.path.join(a, f)), numbers(os.path.join(b, f))
        if "status ok" not in ta or ta != tb:
            bad.append(f)
    if bad:
        print(f"same_points: {len(bad)} of {len(pa | pb)} point(s) differ or are missing, e.g. {bad[:3]}")
        return 1
    print(f"same_points: {len(pa)} points, identical numbers in {a} and {b}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
