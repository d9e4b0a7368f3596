#!/usr/bin/env bash
# Runs the libFuzzer targets (tests/fuzz) on their committed corpora: tools/fuzz.sh [RUNS] [TARGET...]
# (default 1000000 runs each, targets wells table plan). Needs the fuzz preset:
#   tools/setup.sh fuzz      (or: cmake --preset fuzz && cmake --build --preset fuzz)
# New inputs that raise coverage go to build/fuzz/corpus-<target>/ (not the committed corpus); a crash
# writes crash-* in the working directory: add it to tests/fuzz/corpus/<target>/ with the fix.
# libFuzzer's whole log goes to build/fuzz/fuzz_<target>.log (progress lines every few seconds);
# stdout gets its final stat:: lines and any error.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-1000000}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(wells table plan)
for t in "${targets[@]}"; do
  out="$here/build/fuzz/corpus-$t"
  mkdir -p "$out"
  echo "fuzz_$t: $runs runs"
  # libhdf5 leaks on some corrupted files (its own error path, see README): leaks are not checked there.
  extra=(); [ "$t" = table ] && extra=(-detect_leaks=0)
  log="$here/build/fuzz/fuzz_$t.log"
  "$here/build/fuzz/tests/fuzz/fuzz_$t" "${extra[@]}" -runs="$runs" -max_len=65536 -print_final_stats=1 \
    "$out" "$here/tests/fuzz/corpus/$t" >"$log" 2>&1 || true
  grep -E '^(stat::|#[0-9]+ *DONE|==[0-9]+==ERROR|SUMMARY)' "$log" || true
done
