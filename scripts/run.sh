#!/usr/bin/env bash
# The main job: sets up and builds ssaobench, renders the ambient-occlusion
# reference of every view of every built-in scene into out/references/ (EXR
# with AO, standard errors, depth, normals, mask, and a preview PNG each),
# then sweeps every SSAO method over the built-in scenes into out/sweep/ with
# its speed-against-error plots. References are cached (see README.md), so a
# second run is quicker. Extra arguments go to every `ssaobench reference`
# call (for example --rays 1024).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/setup.sh

bin=build/bench/ssaobench
mkdir -p out/references
for scene in $("$bin" scenes --builtin-names); do
  "$bin" reference --scene "$scene" --view all --out "out/references/$scene.exr" "$@"
done
echo "references in out/references/ (open the .png previews to look at them)"

# Every SSAO method at 16, 24 and 32 samples on every built-in scene, at
# 256 x 256, scored against the references (resumes if interrupted), and the
# speed-against-error pictures.
scenes=$("$bin" scenes --builtin-names | paste -sd, -)
"$bin" sweep --scenes "$scenes" --methods all --samples 16,24,32 --width 256 --height 256 \
  --frames 3 --out out/sweep
MPLBACKEND=Agg /usr/bin/python3 scripts/plot_sweep.py out/sweep --samples 24
echo "sweep in out/sweep/sweep.csv; pictures in out/sweep/plots/ and out/sweep/rows/"
