#!/usr/bin/env bash
# Remakes the bundled examples (examples/bodies/): meshes our own generator made from
# MakeHuman's CC0 assets, so that the main job, the page and the tests that need "a body" run
# on a machine without MakeHuman's data. Needs the data (../shared/data/makehuman, or
# $SKINPOSE_MAKEHUMAN). The same seeds give the same files.
#   body_full.ply     a body at MakeHuman's full resolution (13380 vertices) in a library pose
#                     (seed 2026)
#   body_1..3.ply     bodies at 4000 vertices in library poses (standing, fighting; seed 31)
#   pose_1..4.ply     posed bodies at 4000 vertices, the native protocol (seed 31): MakeHuman's
#                     own skinning, held-out and extreme poses
#   motion_1.glb      body_3 animated by the shipped model like BCN_Epileptic.X's animation
#                     (Debian's assimp-testmodels, BSD), 10 frames a second: an animated
#                     reference for the page, and what `transfer -o OUT.glb` writes
#   examples.json     the page's menus
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=${SKINPOSE:-./build/apps/skinpose/skinpose}
data=${SKINPOSE_MAKEHUMAN:-../shared/data/makehuman}
[[ -d $data ]] || { echo "make_examples: MakeHuman data not found at $data (set SKINPOSE_MAKEHUMAN)" >&2; exit 1; }
out=examples/bodies
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$skinpose" generate --out "$work/full" --pairs 1 --seed 2026 --full-resolution --library-poses 1 --body "makehuman:$data" > /dev/null 2>&1
"$skinpose" generate --out "$work/generated" --pairs 4 --seed 31 --vertices 4000 --library-poses 1 --body "makehuman:$data" > /dev/null 2>&1
"$skinpose" generate --out "$work/native" --pairs 4 --seed 31 --vertices 4000 --protocol native --body "makehuman:$data" > /dev/null 2>&1
mkdir -p "$work/bodies"
"$skinpose" convert "$work/full/00000_source.obj" "$work/bodies/body_full.ply" > /dev/null
for i in 1 2 3; do "$skinpose" convert "$work/generated/0000$((i - 1))_source.obj" "$work/bodies/body_$i.ply" > /dev/null; done
for i in 1 2 3 4; do "$skinpose" convert "$work/native/0000$((i - 1))_reference.obj" "$work/bodies/pose_$i.ply" > /dev/null; done
bcn=/usr/share/assimp/models/X/BCN_Epileptic.X
[[ -f $bcn ]] || { echo "make_examples: $bcn not found (Debian: apt-get install assimp-testmodels)" >&2; exit 1; }
"$skinpose" transfer --source "$work/bodies/body_3.ply" --reference-sequence "$bcn" --fps 10 -o "$work/bodies/motion_1.glb" > /dev/null 2>&1
cat > "$work/bodies/examples.json" <<'JSON'
{"sources": [{"name": "body 1", "file": "body_1.ply"}, {"name": "body 2", "file": "body_2.ply"}, {"name": "body 3", "file": "body_3.ply"},
             {"name": "body (13380 vertices)", "file": "body_full.ply"}],
 "references": [{"name": "pose 1", "file": "pose_1.ply"}, {"name": "pose 2", "file": "pose_2.ply"}, {"name": "pose 3", "file": "pose_3.ply"},
                {"name": "pose 4", "file": "pose_4.ply"}, {"name": "animation: BCN's dance (34 frames)", "file": "motion_1.glb", "animated": true}]}
JSON
rm -rf "$out"
mkdir -p "$(dirname "$out")"
mv "$work/bodies" "$out"
du -ch "$out"/* | tail -1
echo "make_examples: wrote $out"
