#!/usr/bin/env bash
# A screenshot of README.md's first screen as a browser shows it (the teaser
# and what follows): cmark-gfm renders the Markdown as GitHub flavours it
# (tables, autolinks), in a page beside the README so that its relative
# images resolve, and headless Chromium takes the screenshot. Fails when an
# image the README links does not load.
#   scripts/readme_screenshot.sh SCREENSHOT.png [README.md] [HEIGHT]
# Exit 0: written; 1: a broken image or no screenshot; 77: no chromium or
# no cmark-gfm (apt-get install chromium cmark-gfm).
set -euo pipefail
shot=$(realpath -m "${1:?usage: scripts/readme_screenshot.sh SCREENSHOT.png [README.md] [HEIGHT]}")
readme=$(realpath "${2:-README.md}")
height=${3:-1100}
browser=$(command -v chromium || command -v chromium-browser || true)
for tool in "$browser" "$(command -v cmark-gfm || true)"; do
  if [[ -z $tool ]]; then
    echo "readme_screenshot: needs chromium and cmark-gfm (apt-get install chromium cmark-gfm)" >&2
    exit 77
  fi
done
page="$(dirname "$readme")/.readme-screenshot.html"
trap 'rm -f "$page"' EXIT
{
  echo "<!doctype html><meta charset='utf-8'><style>"
  echo "body{font-family:-apple-system,'Segoe UI',Helvetica,Arial,sans-serif;font-size:16px;line-height:1.5;"
  echo "max-width:980px;margin:2em auto;padding:0 2em;color:#1f2328}img{max-width:100%}"
  echo "table{border-collapse:collapse}td,th{border:1px solid #d0d7de;padding:6px 13px}"
  echo "pre{background:#f6f8fa;padding:16px;overflow:auto;font-size:85%}h1,h2{border-bottom:1px solid #d8dee4}</style>"
  cmark-gfm -e table -e autolink -e strikethrough "$readme"
  echo "<script>addEventListener('load', () => { const bad = [...document.images]" \
    ".filter(i => !i.complete || i.naturalWidth === 0).map(i => i.getAttribute('src'));" \
    "document.title = document.images.length + ' images, ' + bad.length + ' broken ' + bad.join(' '); });</script>"
} >"$page"
run() {
  timeout 120 "$browser" --headless=new --no-sandbox --disable-gpu --hide-scrollbars \
    --virtual-time-budget=10000 "$@" 2>/dev/null
}
probed=$(run --dump-dom "file://$page" | grep -o '<title>[^<]*' | sed 's/<title>//')
echo "README: ${probed:-the probe did not run}"
rm -f "$shot"
run --window-size=1280,"$height" --screenshot="$shot" "file://$page" >/dev/null
[[ -s $shot ]] || { echo "README: no screenshot"; exit 1; }
echo "README: first screen in $shot"
[[ $probed == *" images, 0 broken"* ]]
