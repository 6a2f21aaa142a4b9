#!/usr/bin/env bash
# The reference against its floor, whole process against whole process
# (issue 15): `ssaobench reference --no-cache` of a card's first view against
# `reference_rays --bare-process` (load, BVH, primary hits and a bare
# rtcOccluded1M loop of the same rays, writing nothing), alternated, each
# three times; prints the medians and floor / reference (1 = at the floor).
# Usage: bench/perf/reference_whole_process.sh [BUILD_DIR] [CARD ...]
set -euo pipefail
build=${1:-build}
shift || true
cards=("$@")
[ ${#cards[@]} -gt 0 ] || cards=(sibenik living-room)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
seconds() { local start end; start=$(date +%s.%N); "$@" >"$tmp/out" 2>&1 || { cat "$tmp/out"; exit 1; }; end=$(date +%s.%N); awk -v a="$start" -v b="$end" 'BEGIN { print b - a }'; }
median() { printf '%s\n' "$@" | sort -g | sed -n 2p; }
echo "# reference_whole_process: 512x512, 256 rays per pixel per definition, median of 3, alternated"
printf '%-14s %10s %10s %8s\n' card floor_s reference_s ratio
for card in "${cards[@]}"; do
    floor=() ref=()
    for _ in 1 2 3; do
        floor+=("$(seconds "$build/bench/perf/reference_rays" --bare-process "$card" --size 512 --rays 256)")
        ref+=("$(seconds "$build/bench/ssaobench" reference --scene "$card" --no-cache --width 512 --height 512 --rays 256 --out "$tmp/ref.exr")")
    done
    f=$(median "${floor[@]}")
    r=$(median "${ref[@]}")
    printf '%-14s %10.3f %10.3f %8.3f\n' "$card" "$f" "$r" "$(awk -v f="$f" -v r="$r" 'BEGIN { print f / r }')"
    grep "times (s)" "$tmp/out" | sed "s/^/# $card reference, last run: /"
done
