#!/usr/bin/env bash
# Runs one fuzz harness the way CTest and scripts/fuzz.sh need:
#   run_fuzzer.sh replay HARNESS CORPUS [MORE]  every file of CORPUS (and of MORE,
#                                              when it exists) once
#   run_fuzzer.sh run HARNESS CORPUS RUNS SEED [MORE]  RUNS inputs from seed SEED
#   run_fuzzer.sh long HARNESS CORPUS SECONDS SEED NEW [MORE]  for SECONDS; new
#                                              inputs go to NEW
# New inputs of `run` go to a temporary folder that is removed, so that the
# committed corpus changes only when someone copies a long run's finds into it.
# Inputs that fail are kept in the working folder (crash-*, leak-*, timeout-*,
# oom-*). Any crash, sanitizer report, leak, timeout (-timeout) or memory use beyond
# -rss_limit_mb is a non-zero exit, with the input saved under crash-* etc.
set -euo pipefail
mode=$1 harness=$2 corpus=$3
limits=(-timeout=20 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
case $mode in
replay)
  shopt -s nullglob
  files=("$corpus"/*)
  [[ -n ${4:-} && -d $4 ]] && files+=("$4"/*)
  ((${#files[@]})) || { echo "run_fuzzer.sh: $corpus has no inputs" >&2; exit 1; }
  exec "$harness" "${limits[@]}" "${files[@]}"
  ;;
run)
  new=$(mktemp -d)
  trap 'rm -rf "$new"' EXIT
  # crash-*, leak-*, timeout-* and oom-* inputs stay in the working folder.
  more=()
  [[ -n ${6:-} && -d $6 ]] && more=("$6")
  "$harness" "${limits[@]}" -runs="$4" -seed="$5" "$new" "$corpus" "${more[@]}"
  ;;
long)
  mkdir -p "$6"
  more=()
  [[ -n ${7:-} && -d $7 ]] && more=("$7")
  exec "$harness" "${limits[@]}" -max_total_time="$4" -seed="$5" "$6" "$corpus" "${more[@]}"
  ;;
*)
  echo "run_fuzzer.sh: unknown mode '$mode' (replay, run or long)" >&2
  exit 2
  ;;
esac
