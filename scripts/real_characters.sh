#!/usr/bin/env bash
# The real-character benchmark (docs/real_characters.md): four humanoids from Debian packages,
# each posed by its own animation (`skinpose eval --real`), with a picture per character.
# BCN_Epileptic.X comes with assimp-testmodels and the minetest player with minetest-data
# (scripts/setup.sh installs both); the maidroid and the armoured player come out of their
# minetest mod packages, downloaded and unpacked here (they would install the whole game).
# The files are read where they are; nothing is copied into the project.
# Usage: scripts/real_characters.sh [OUT_DIR] [MODEL...]   (default: runs/real, the shipped model)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/real}
shift || true
skinpose=./build/apps/skinpose/skinpose
characters=$out/characters
mkdir -p "$characters" "$out/packages"
ln -sf /usr/share/assimp/models/X/BCN_Epileptic.X "$characters/"
ln -sf /usr/share/games/minetest/games/minetest_game/mods/player_api/models/character.b3d "$characters/"
mods=$out/packages/unpacked/usr/share/games/minetest/mods
if [[ ! -f $mods/maidroid/maidroid/models/maidroid.b3d || ! -f $mods/3d_armor/3d_armor/models/3d_armor_character.b3d ]]; then
  (cd "$out/packages" && apt-get download minetest-mod-maidroid minetest-mod-3d-armor)
  for deb in "$out"/packages/*.deb; do dpkg-deb -x "$deb" "$out/packages/unpacked"; done
fi
ln -sf "$(realpath "$mods/maidroid/maidroid/models/maidroid.b3d")" "$characters/"
ln -sf "$(realpath "$mods/3d_armor/3d_armor/models/3d_armor_character.b3d")" "$characters/"
models=()
for model in "$@"; do models+=(--model "$model"); done
"$skinpose" --threads "${THREADS:-2}" eval --real "$characters" "${models[@]}" --picture "$out/pictures" --json "$out/report.json"
