#!/usr/bin/env bash
# The main job on the shipped defaults: the generator makes two MakeHuman bodies (different
# shapes and poses), and the shipped model poses the first like the second.
#   build/demo/result.obj  the source's mesh (its vertices and faces) in the reference's pose
#   build/demo/result.png  source | reference | result
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=./build/apps/skinpose/skinpose
data=${SKINPOSE_MAKEHUMAN:-../shared/data/makehuman}
if [[ ! -d $data ]]; then
  echo "main job: MakeHuman data not found at $data (set SKINPOSE_MAKEHUMAN); skipping the demo transfer"
  exit 0
fi
out=build/demo
"$skinpose" generate --out "$out/pair" --pairs 1 --seed 2026 --full-resolution --body "makehuman:$data"
"$skinpose" transfer --source "$out/pair/00000_source.obj" --reference "$out/pair/00000_reference.obj" \
  -o "$out/result.obj" --render "$out/result.png"
"$skinpose" info "$out/result.obj"
echo "main job: wrote $out/result.obj and $out/result.png"
