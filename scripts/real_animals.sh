#!/usr/bin/env bash
# The real animal of issue 17 (docs/animals.md): 0 A.D.'s horse, posed by its own walk, trot
# and gallop (`skinpose eval --real`), with a picture per clip. Debian's 0ad-data (1.38 GB,
# CC-BY-SA 3.0, Wildfire Games) holds the game's art in one zip; the .deb is downloaded (it
# would install the whole game), the horse's mesh and three animations unzipped from it, each
# clip in its own folder beside a copy of the mesh (a PMD's animations are the .psa files
# named after it, io/zero_ad_io.h). Nothing is copied into the project.
# Usage: scripts/real_animals.sh [OUT_DIR] [MODEL...]   (default: runs/animals, models/skinpose-quadruped.pt)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/animals}
shift || true
skinpose=./build/apps/skinpose/skinpose
zip=$out/package/usr/share/games/0ad/mods/public/public.zip
if [[ ! -f $zip ]]; then
  mkdir -p "$out/package"
  (cd "$out/package" && apt-get download 0ad-data)
  dpkg-deb --fsys-tarfile "$out"/package/0ad-data_*.deb | tar -x -C "$out/package" ./usr/share/games/0ad/mods/public/public.zip
fi
art=$out/art
unzip -o -q "$zip" art/meshes/skeletal/horse.dae.cached.pmd 'art/animation/quadraped/horse_walk.dae.cached.psa' \
  'art/animation/quadraped/horse_trot.dae.cached.psa' 'art/animation/quadraped/horse_gallop.dae.cached.psa' -d "$out"
characters=()
for clip in walk trot gallop; do
  mkdir -p "$out/characters/$clip"
  cp "$art/meshes/skeletal/horse.dae.cached.pmd" "$out/characters/$clip/horse_$clip.pmd"
  cp "$art/animation/quadraped/horse_$clip.dae.cached.psa" "$out/characters/$clip/horse_${clip}_clip.psa"
  characters+=("$out/characters/$clip/horse_$clip.pmd")
done
models=()
for model in "${@:-models/skinpose-quadruped.pt}"; do models+=(--model "$model"); done
"$skinpose" --threads "${THREADS:-2}" eval --real "${characters[@]}" "${models[@]}" --picture "$out/pictures" --json "$out/report.json"
