#!/usr/bin/env bash
# The main job: sets up and builds ssaobench, then renders the ambient-
# occlusion reference of every view of every built-in scene into
# out/references/ (EXR with AO, standard errors, depth, normals, mask, and a
# preview PNG each). References are cached (see README.md), so a second run
# is immediate. Extra arguments go to every `ssaobench reference` call
# (for example --rays 1024).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/setup.sh

bin=build/bench/ssaobench
mkdir -p out/references
for scene in $("$bin" scenes --builtin-names); do
  "$bin" reference --scene "$scene" --view all --out "out/references/$scene.exr" "$@"
done
echo "references in out/references/ (open the .png previews to look at them)"
