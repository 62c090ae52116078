#!/usr/bin/env bash
# The example bodies and poses of `skinpose serve`'s page, written beside the binary as
# web/examples/ with examples.json listing them: four bodies from our generator (standing,
# library poses) and four poses of the native protocol (MakeHuman's own skinning, held-out
# poses). Skips with a message where MakeHuman's data is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=./build/apps/skinpose/skinpose
data=${SKINPOSE_MAKEHUMAN:-../shared/data/makehuman}
out=build/apps/skinpose/web/examples
if [[ ! -d $data ]]; then
  echo "web examples: MakeHuman data not found at $data (set SKINPOSE_MAKEHUMAN); the page offers file pickers only"
  exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for protocol in generated native; do
  "$skinpose" generate --out "$work/$protocol" --pairs 4 --seed 31 --vertices 4000 --protocol "$protocol" --body "makehuman:$data" > /dev/null 2>&1
done
mkdir -p "$work/examples"
entries_sources=() entries_references=()
for i in 0 1 2 3; do
  cp "$work/generated/0000${i}_source.obj" "$work/examples/body_$((i + 1)).obj"
  cp "$work/native/0000${i}_reference.obj" "$work/examples/pose_$((i + 1)).obj"
  entries_sources+=("{\"name\": \"body $((i + 1))\", \"file\": \"body_$((i + 1)).obj\"}")
  entries_references+=("{\"name\": \"pose $((i + 1))\", \"file\": \"pose_$((i + 1)).obj\"}")
done
join() { local IFS=,; echo "$*"; }
echo "{\"sources\": [$(join "${entries_sources[@]}")], \"references\": [$(join "${entries_references[@]}")]}" > "$work/examples/examples.json"
mkdir -p "$(dirname "$out")"
rm -rf "$out.tmp" "$out"
mv "$work/examples" "$out"
echo "web examples: wrote $out (4 bodies, 4 poses)"
