#!/usr/bin/env bash
# Issue 20: `cmake --install` into a temporary prefix, then from an unrelated directory the installed
# chanfrac designs a well file on the installed table, links no MPI, and its man page and bash completion
# work. Usage: test_install.sh CMAKE BUILD_DIR SOURCE_DIR
set -euo pipefail
cmake=$1 build=$2 src=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
P=$tmp/prefix
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

"$cmake" --install "$build" --prefix "$P" >"$tmp/install.log" || fail "cmake --install: $(cat "$tmp/install.log")"
for f in bin/chanfrac share/chanfrac/tables/default.h5 share/chanfrac/tables/default-20-40.h5 \
  share/chanfrac/wells/shengli-a11.csv share/man/man1/chanfrac.1 share/bash-completion/completions/chanfrac; do
  [ -e "$P/$f" ] || fail "not installed: $f"
done

# 1. An unrelated directory, no CHANFRAC_TABLE: the answer comes from the installed table.
mkdir "$tmp/elsewhere"
cp "$src/data/wells/shengli-a11.csv" "$tmp/elsewhere/W.csv"
cd "$tmp/elsewhere"
out=$(env -u CHANFRAC_TABLE "$P/bin/chanfrac" design W.csv) || fail "design W.csv exited $?"
grep -q "^table: $P/share/chanfrac/tables/default.h5 " <<<"$out" ||
  fail "design did not read the installed table: $(grep '^table:' <<<"$out")"
grep -q "7 wells designed, 0 rejected" <<<"$out" || fail "design: $(head -1 <<<"$out")"
# CHANFRAC_TABLE comes before the install's table, and must exist when set.
cp "$P/share/chanfrac/tables/default.h5" "$tmp/mine.h5"
out=$(CHANFRAC_TABLE=$tmp/mine.h5 "$P/bin/chanfrac" design W.csv) || fail "CHANFRAC_TABLE design exited $?"
grep -q "^table: $tmp/mine.h5 " <<<"$out" || fail "CHANFRAC_TABLE was not used"
rc=0
CHANFRAC_TABLE=$tmp/none.h5 "$P/bin/chanfrac" design W.csv >/dev/null 2>"$tmp/err" || rc=$?
[ "$rc" = 2 ] && grep -q "none.h5' (CHANFRAC_TABLE) does not exist" "$tmp/err" ||
  fail "missing CHANFRAC_TABLE: exit $rc, $(cat "$tmp/err")"

# 2. No MPI runtime needed by chanfrac (the MPI runner is chanfrac-mpi-campaign).
n=$(ldd "$P/bin/chanfrac" | grep -c mpi || true)
[ "$n" = 0 ] || fail "chanfrac links $n MPI libraries: $(ldd "$P/bin/chanfrac" | grep mpi)"

# 3. The man page renders and holds every command and the exit codes.
page=$(MANPAGER=cat MANWIDTH=100 man -l "$P/share/man/man1/chanfrac.1" 2>"$tmp/man.err") ||
  fail "man -l: $(cat "$tmp/man.err")"
for want in "EXIT STATUS" CHANFRAC_TABLE "chanfrac design" "chanfrac campaign run" "chanfrac dem cell"; do
  grep -q "$want" <<<"$page" || fail "man page lacks '$want'"
done

# 4. The bash completion completes commands, subcommands and options.
complete_words() { # words typed so far (the last one being completed) -> the candidates
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _chanfrac; echo "${COMPREPLY[*]}"' \
    _ "$P/share/bash-completion/completions/chanfrac" "$@"
}
[ "$(complete_words chanfrac des)" = design ] || fail "completion 'des': $(complete_words chanfrac des)"
[ "$(complete_words chanfrac campaign st)" = status ] || fail "completion 'campaign st'"
[ "$(complete_words chanfrac design W.csv --tab)" = --table ] || fail "completion 'design --tab'"
[ "$(complete_words chanfrac dem cell --th)" = --threads ] || fail "completion 'dem cell --th'"
echo "install test: ok ($P)"
