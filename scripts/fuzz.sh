#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ with clang, ASan and UBSan in
# build-fuzz/ (scripts/setup.sh installs clang), then
#   scripts/fuzz.sh                 replays each corpus and fuzzes each harness for a
#                                   fixed number of inputs from a fixed seed (CTest;
#                                   what CI runs; FUZZ_RUNS overrides the count)
#   scripts/fuzz.sh long SECONDS DIR  fuzzes each harness for SECONDS, two at a time,
#                                   from seed 1, starting from the seeds and what
#                                   earlier runs found: logs, new inputs (DIR/NAME/new)
#                                   and any failing input under DIR/NAME/. To keep
#                                   what a run found, merge it into
#                                   results/reliability/fuzz-corpus/NAME (fuzz/README.md).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
harnesses=(gltf obj card exr_compare)
jobs=$(nproc 2>/dev/null || echo 2)
cxx=$(command -v clang++-14 || command -v clang++ || true)
cc=$(command -v clang-14 || command -v clang || true)
if [[ -z $cxx || -z $cc ]]; then
  echo "fuzz.sh: clang not found; run scripts/setup.sh (it installs clang-14)" >&2
  exit 1
fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSSAOBENCH_FUZZ=ON \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" \
  -DSSAOBENCH_FUZZ_RUNS="${FUZZ_RUNS:-20000}" >/dev/null
cmake --build build-fuzz -j "$jobs"

if [[ ${1:-} != long ]]; then
  exec ctest --test-dir build-fuzz --output-on-failure -j "$jobs"
fi
seconds=${2:?"usage: scripts/fuzz.sh long SECONDS DIR"}
out=${3:?"usage: scripts/fuzz.sh long SECONDS DIR"}
mkdir -p "$out"
root=$PWD
run_one() {
  local name=$1 dir="$out/$1"
  mkdir -p "$dir"
  # failing inputs (crash-*, leak-*, ...) land in the working folder, DIR/NAME
  (cd "$dir" && "$root/fuzz/run_fuzzer.sh" long "$root/build-fuzz/fuzz/fuzz_$name" \
    "$root/fuzz/corpus/$name" "$seconds" 1 new "$root/results/reliability/fuzz-corpus/$name" \
    >log.txt 2>&1) && echo "$name: done" ||
    echo "$name: FAILED (exit $?; see $dir/log.txt)"
}
for ((i = 0; i < ${#harnesses[@]}; i += jobs)); do
  for name in "${harnesses[@]:i:jobs}"; do
    run_one "$name" &
  done
  wait
done
