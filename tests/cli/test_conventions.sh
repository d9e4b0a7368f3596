#!/usr/bin/env bash
# Issues 19 and 20: chanfrac behaves like a command-line tool of its field. Did-you-mean for commands,
# options and well columns; `-` reads standard input; a store that does not exist is bad input (exit 2);
# a standard output that cannot be written (/dev/full) is exit 3, never a silent 0; every --help has
# examples and the exit codes; --version everywhere; bench_dem --help prints help and does not run.
# Usage: test_conventions.sh CHANFRAC BENCH_DEM BENCH_DESIGN SOURCE_DIR
set -uo pipefail
exe=$1 bench_dem=$2 bench_design=$3 src=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
wells=$src/data/wells/shengli-a11.csv
table=$src/data/tables/default.h5

# expect CODE PATTERN CMD...: CMD exits CODE and its stderr matches PATTERN (grep -E).
expect() {
  local code=$1 pattern=$2
  shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  [ "$rc" = "$code" ] || fail "$* exited $rc, not $code: $(head -3 "$tmp/err")"
  grep -qE -- "$pattern" "$tmp/err" || fail "$*: stderr lacks /$pattern/: $(head -3 "$tmp/err")"
}

# --- did you mean
expect 2 "unknown command 'desing' \(did you mean 'design'\?\)" "$exe" desing "$wells"
expect 2 "chanfrac campaign: unknown command 'stauts' \(did you mean 'status'\?\)" "$exe" campaign stauts x
expect 2 "unknown option '--tabel' \(did you mean '--table'\?\)" "$exe" design "$wells" --tabel "$table"
expect 2 "unknown option '--band-fractoin' \(did you mean '--band-fraction'\?\)" \
  "$exe" design "$wells" --band-fractoin=0.8
sed 's/^id,type,/id,typ,/' "$wells" >"$tmp/typo.csv"
expect 2 "unknown column 'typ' \(did you mean 'type'\?\)" "$exe" design "$tmp/typo.csv" --table "$table"

# --- `-` is standard input: the same answer as the file
"$exe" design "$wells" --table "$table" --format csv >"$tmp/file.csv" 2>/dev/null || fail "design FILE"
"$exe" design - --table "$table" --format csv <"$wells" >"$tmp/stdin.csv" 2>/dev/null || fail "design -"
cmp -s "$tmp/file.csv" "$tmp/stdin.csv" || fail "design - differs from design FILE"
[ "$(wc -l <"$tmp/stdin.csv")" -ge 8 ] || fail "design - printed $(wc -l <"$tmp/stdin.csv") lines"

# --- a store or plan that does not exist is bad input
expect 2 "--store '$tmp/typo/' does not exist" "$exe" campaign status "$src/data/plans/ci.toml" --store "$tmp/typo/"
expect 2 "--store '$tmp/typo/' does not exist" "$exe" campaign assemble "$src/data/plans/ci.toml" --store "$tmp/typo/"
expect 2 "does not exist" "$exe" campaign status "$tmp/no-plan.toml"

# --- stdout that cannot be written: exit 3 with a message, for every kind of command
full() { expect 3 "cannot write standard output" "$@"; }
if [ -w /dev/full ]; then
  full sh -c '"$0" "$@" >/dev/full' "$exe" design "$wells" --table "$table" --format csv
  full sh -c '"$0" "$@" >/dev/full' "$exe" design "$wells" --table "$table"
  full sh -c '"$0" "$@" >/dev/full' "$exe" conductivity --porosity 0.35 --aperture-mm 4 --mesh 20/40 --tau 0.75
  full sh -c '"$0" "$@" >/dev/full' "$exe" table info "$table"
  full sh -c '"$0" "$@" >/dev/full' "$exe" campaign list "$src/data/plans/ci.toml"
  full sh -c '"$0" "$@" >/dev/full' "$exe" campaign status "$src/data/plans/default.toml" \
    --store "$src/data/campaign/default"
  full sh -c '"$0" "$@" >/dev/full' "$exe" --help
  full sh -c '"$0" "$@" >/dev/full' "$exe" completion bash
else
  echo "note: /dev/full not writable here: the stdout checks were skipped"
fi

# --- an MPI launch: chanfrac hands over to chanfrac-mpi-campaign (exec), which refuses a world of one
# rank under a launch of several (srun without an MPI plugin), and a chanfrac without it beside says so.
mpi_exe=$(dirname "$exe")/chanfrac-mpi-campaign
if [ -x "$mpi_exe" ]; then
  expect 3 "^chanfrac-mpi-campaign: error: launched as 2 tasks, but MPI sees a world of 1 rank" \
    env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_COMM_WORLD_SIZE=2 \
    "$exe" campaign run "$src/data/plans/ci.toml" --store "$tmp/mpi-store" --out "$tmp/mpi.h5"
  [ -e "$tmp/mpi-store" ] && fail "the refused MPI launch created its store"
fi
mkdir "$tmp/lonely" && cp "$exe" "$tmp/lonely/chanfrac"
expect 3 "chanfrac-mpi-campaign cannot be run \(No such file or directory\)" \
  env OMPI_COMM_WORLD_SIZE=2 "$tmp/lonely/chanfrac" campaign run "$src/data/plans/ci.toml" \
  --store "$tmp/lonely-store"

# --- every command's --help: examples and the exit codes; --version
for path in "" $("$exe" completion commands | tr ' ' '+'); do
  words=${path//+/ }
  # shellcheck disable=SC2086
  help=$("$exe" $words --help) || fail "chanfrac $words --help exited $?"
  grep -q "^Exit codes: 0 ok; 1 answered, with rejections" <<<"$help" || fail "chanfrac $words --help: no exit codes"
  grep -q "^Examples\?:" <<<"$help" || fail "chanfrac $words --help: no examples"
done
v=$("$exe" --version) && grep -qE "^chanfrac [0-9]+\.[0-9]+\.[0-9]+ \(" <<<"$v" || fail "chanfrac --version"
if [ -x "$mpi_exe" ]; then
  v=$("$mpi_exe" --version) && grep -q "^chanfrac-mpi-campaign " <<<"$v" || fail "chanfrac-mpi-campaign --version"
  v=$("$mpi_exe" --help) && grep -q "^Exit codes:" <<<"$v" || fail "chanfrac-mpi-campaign --help: no exit codes"
fi
for tool in "$bench_dem" "$bench_design"; do
  name=$(basename "$tool")
  v=$(timeout 10 "$tool" --version) && grep -q "^$name (chanfrac " <<<"$v" || fail "$name --version"
  out=$(timeout 10 "$tool" --help) || fail "$name --help exited $? (or ran the benchmark)"
  grep -q "^Usage: $name" <<<"$out" || fail "$name --help: no usage"
  grep -q "^chanfrac \|ms per" <<<"$out" && fail "$name --help ran the benchmark"
done

[ "$failures" = 0 ] && echo "conventions: ok" || echo "conventions: $failures failure(s)"
exit $((failures > 0))
