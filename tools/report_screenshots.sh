#!/bin/sh
# Screenshots of a chanfrac report as a reader sees it, by headless Chromium (Debian package `chromium`;
# a developer check, not a CI dependency): the first screen, then each section named after it, through an
# iframe that scrolls to the #fragment (headless Chromium does not scroll the page itself).
#   tools/report_screenshots.sh REPORT_DIR OUT_PREFIX [SECTION_ID ...]
# writes OUT_PREFIX-first-screen.png and OUT_PREFIX-<section>.png at 1280 x 1000. docs/images/report-*.png:
#   B=build/ci/src/cli/chanfrac
#   $B report --table data/tables/default.h5 --wells data/wells/shengli-a11.csv --out /tmp/report
#   tools/report_screenshots.sh /tmp/report /tmp/shot wells_conductivity_vs_tau wells_tornado schedule
set -eu
[ $# -ge 2 ] || { echo "usage: $0 REPORT_DIR OUT_PREFIX [SECTION_ID ...]" >&2; exit 2; }
dir=$(cd "$1" && pwd)
out=$2
shift 2
[ -f "$dir/index.html" ] || { echo "$0: no $dir/index.html (run chanfrac report --out $dir first)" >&2; exit 2; }
command -v chromium >/dev/null || { echo "$0: chromium not found (apt-get install -y --no-install-recommends chromium)" >&2; exit 2; }
shot() {  # URL PNG
  chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=3000 \
    --window-size=1280,1000 --screenshot="$2" "$1" 2>/dev/null
  [ -s "$2" ] || { echo "$0: no screenshot $2" >&2; exit 3; }
  echo "$2"
}
shot "file://$dir/index.html" "$out-first-screen.png"
frame="$dir/.screenshot-frame.html"
trap 'rm -f "$frame"' EXIT
for id in "$@"; do
  printf '<html><body style="margin:0"><iframe src="index.html#%s" style="width:1280px;height:1000px;border:0"></iframe></body></html>\n' "$id" >"$frame"
  shot "file://$frame" "$out-$id.png"
done
