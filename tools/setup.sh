#!/usr/bin/env bash
# Installs every Debian package chanfrac needs (build, tests, report, MPI campaign) and builds it.
# Usage: tools/setup.sh [preset] [--slurm]   (preset: release (default), ci, dev, asan-ubsan, fuzz)
#   --slurm also installs slurm-wlm and munge for tools/slurm/local_cluster.sh (not needed to build or test)
# Debian 12. Runs as root or with sudo. Nothing is downloaded from outside Debian's archive.
set -euo pipefail
preset=release slurm=0
for a in "$@"; do
  case $a in
    --slurm) slurm=1 ;;
    *) preset=$a ;;
  esac
done
here=$(cd "$(dirname "$0")/.." && pwd)
packages=(build-essential cmake ninja-build pkg-config git
  libnlopt-cxx-dev libeigen3-dev libgsl-dev libhdf5-dev libcli11-dev libfmt-dev doctest-dev
  libtomlplusplus-dev libfftw3-dev nlohmann-json3-dev libopenmpi-dev openmpi-bin gnuplot-nox clang-format clang-tidy
  help2man man-db   # the man page at build time; `man -l` in tests/cli/test_install.sh
  jq)   # tools/compare_tables.sh and its test
if ((slurm)); then packages+=(slurm-wlm munge); fi
# The fuzz preset (tests/fuzz, libFuzzer) needs clang with its runtime and OpenMP; no other preset does.
if [ "$preset" = fuzz ]; then packages+=(clang libclang-rt-14-dev libomp-dev); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
cd "$here"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
echo "setup: built build/$preset/src/cli/chanfrac"
