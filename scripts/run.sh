#!/usr/bin/env bash
# The main job: sets up and builds ssaobench, renders the ambient-occlusion
# reference of every view of every built-in scene into out/references/ (EXR
# with AO, standard errors, depth, normals, mask, and a preview PNG each),
# then runs `ssaobench reproduce --quick` into out/reproduce/ (its report and
# pictures). References are cached (see README.md), so a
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

# The paper's experiments, quick: every SSAO method at 16, 24 and 32 samples
# on every built-in scene (the hard cases included) at 256 x 256, scored
# against the references (resumes if interrupted), with the report.
"$bin" reproduce --quick --out out/reproduce
echo "report: out/reproduce/report.html (sweep.csv, rows/, plots/ beside it)"
