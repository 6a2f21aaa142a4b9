#!/usr/bin/env bash
# Opens a report folder's report.html and viewer.html in headless Chromium
# (Debian's chromium) as a reader would, from the file: fails on a script
# error, on a broken image, and on a viewer whose picture does not change when
# flipped, mapped or split; writes a screenshot of the report's first screen.
#   scripts/browser_check.sh DIR [SCREENSHOT.png]   (default DIR/first-screen.png)
# Exit 0: all held; 1: a check failed; 77: no chromium.
set -euo pipefail
dir=$(cd "$1" && pwd)
shot=${2:-$dir/first-screen.png}
browser=$(command -v chromium || command -v chromium-browser || true)
if [[ -z $browser ]]; then
  echo "browser_check: chromium not found (apt-get install chromium)" >&2
  exit 77
fi
run() {
  timeout 120 "$browser" --headless=new --no-sandbox --disable-gpu --hide-scrollbars \
    --virtual-time-budget=15000 "$@" 2>&1
}
after() { grep -o "<pre id=\"$1\">[0-9a-z][^<]*" | sed "s/<pre id=\"$1\">//"; }
fail=0

# Script errors while the report loads, and its first screen.
log=$(run --enable-logging=stderr --v=0 --window-size=1280,1000 --screenshot="$shot" "file://$dir/report.html")
if grep -q "Uncaught" <<<"$log"; then
  echo "report.html: script error: $(grep "Uncaught" <<<"$log")"
  fail=1
fi
[[ -s $shot ]] && echo "report.html: first screen in $shot" || { echo "report.html: no screenshot"; fail=1; }

# Broken images, through a copy of the page (beside it, so that its relative
# links resolve) with a probe appended that lists what did not load.
probe="$dir/.browser-check.html"
{
  cat "$dir/report.html"
  echo "<script>addEventListener('load', () => { const bad = [...document.images]" \
    ".filter(i => !i.complete || i.naturalWidth === 0).map(i => i.getAttribute('src'));" \
    "document.body.insertAdjacentHTML('beforeend', '<pre id=\"probe\">' + document.images.length +" \
    "' images, ' + bad.length + ' broken ' + bad.join(' ') + '</pre>'); });</script>"
} >"$probe"
probed=$(run --dump-dom "file://$probe" | after probe)
rm -f "$probe"
echo "report.html: ${probed:-the probe did not run}"
[[ $probed == *" images, 0 broken"* ]] || fail=1

# The viewer drives itself with #selftest: flip, map on, map off, slider.
if [[ -f $dir/viewer.html ]]; then
  out=$(run --enable-logging=stderr --v=0 --dump-dom "file://$dir/viewer.html#selftest")
  result=$(after selftest <<<"$out")
  echo "viewer.html: ${result:-the self-test did not run}"
  [[ $result == *"flip: changed; map: changed; map off: changed; slider: changed"* ]] || fail=1
  if grep -q "Uncaught" <<<"$out"; then
    echo "viewer.html: script error: $(grep "Uncaught" <<<"$out")"
    fail=1
  fi
fi
exit $fail
