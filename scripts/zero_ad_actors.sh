#!/usr/bin/env bash
# 0 A.D.'s people as artist-skinned training bodies (body/artist_body.h, `skinpose train
# --artist-characters F --artist-folder DIR`): every mesh of art/meshes/skeletal/new/ with the
# biped skeleton beside it as NAME.skeleton.xml (which names its bones), less the benchmarks'
# three people (held_out_artist_meshes, train/training_recipe.h). Debian's 0ad-data is
# downloaded once (scripts/zero_ad_art.sh); nothing is copied into the project.
# Usage: scripts/zero_ad_actors.sh OUT_DIR [ZERO_AD_DIR]   (prints OUT_DIR/actors)
set -euo pipefail
cd "$(dirname "$0")/.."
out=$1
source scripts/zero_ad_art.sh
zip=$(zero_ad_zip "${2:-$out}")
unzip -o -q "$zip" 'art/meshes/skeletal/new/*.pmd' art/skeletons/biped.xml -d "$out"
mkdir -p "$out/actors"
for mesh in "$out"/art/meshes/skeletal/new/*.dae.cached.pmd; do
  name=$(basename "$mesh" .dae.cached.pmd)
  case $name in m_tunic_short|f_dress|m_armor_tunic_long) continue ;; esac  # the benchmarks' people
  cp "$mesh" "$out/actors/$name.pmd"
  cp "$out/art/skeletons/biped.xml" "$out/actors/$name.skeleton.xml"
done
echo "$out/actors"
