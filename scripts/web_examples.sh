#!/usr/bin/env bash
# The example bodies and poses of `skinpose serve`'s page, written beside the binary as
# web/examples/ with examples.json listing them: the bundled examples (examples/bodies/)
# always, and where MakeHuman's data is, four bodies from our generator and four poses of the
# native protocol (MakeHuman's own skinning, held-out poses) beside them.
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=./build/apps/skinpose/skinpose
data=${SKINPOSE_MAKEHUMAN:-../shared/data/makehuman}
out=build/apps/skinpose/web/examples
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The bundled examples always (examples/bodies/, our generator's), generated ones beside them
# where MakeHuman's data is.
mkdir -p "$work/examples"
cp examples/bodies/*.ply examples/bodies/*.glb "$work/examples/"
sources=$(python3 -c 'import json; print(json.dumps(json.load(open("examples/bodies/examples.json"))["sources"])[1:-1])')
references=$(python3 -c 'import json; print(json.dumps(json.load(open("examples/bodies/examples.json"))["references"])[1:-1])')
made="bundled"
if [[ -d $data ]]; then
  for protocol in generated native; do
    "$skinpose" generate --out "$work/$protocol" --pairs 4 --seed 31 --vertices 4000 --protocol "$protocol" --body "makehuman:$data" > /dev/null 2>&1
  done
  for i in 0 1 2 3; do
    cp "$work/generated/0000${i}_source.obj" "$work/examples/generated_body_$((i + 1)).obj"
    cp "$work/native/0000${i}_reference.obj" "$work/examples/generated_pose_$((i + 1)).obj"
    sources+=", {\"name\": \"generated body $((i + 1))\", \"file\": \"generated_body_$((i + 1)).obj\"}"
    references+=", {\"name\": \"generated pose $((i + 1))\", \"file\": \"generated_pose_$((i + 1)).obj\"}"
  done
  made="bundled and generated"
else
  echo "web examples: MakeHuman data not found at $data (set SKINPOSE_MAKEHUMAN); the page offers the bundled examples"
fi
echo "{\"sources\": [$sources], \"references\": [$references]}" > "$work/examples/examples.json"
mkdir -p "$(dirname "$out")"
rm -rf "$out"
mv "$work/examples" "$out"
echo "web examples: wrote $out ($made)"
