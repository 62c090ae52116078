# Sourced by the real-character benchmarks (real_characters.sh, cross_characters.sh): the four
# humanoids that come in Debian packages, linked into one folder. BCN_Epileptic.X comes with
# assimp-testmodels and the minetest player with minetest-data (scripts/setup.sh installs
# both); the maidroid and the armoured player come out of their minetest mod packages,
# downloaded and unpacked here (installing them would pull in the whole game). Nothing is
# copied into the project.

# packaged_characters OUT: links them into OUT/characters (unpacking the mods under
# OUT/packages the first time) and prints that folder.
packaged_characters() {
  local out=$1 characters=$1/characters mods=$1/packages/unpacked/usr/share/games/minetest/mods
  mkdir -p "$characters" "$out/packages"
  ln -sf /usr/share/assimp/models/X/BCN_Epileptic.X "$characters/"
  ln -sf /usr/share/games/minetest/games/minetest_game/mods/player_api/models/character.b3d "$characters/"
  if [[ ! -f $mods/maidroid/maidroid/models/maidroid.b3d || ! -f $mods/3d_armor/3d_armor/models/3d_armor_character.b3d ]]; then
    (cd "$out/packages" && apt-get download minetest-mod-maidroid minetest-mod-3d-armor) >&2
    for deb in "$out"/packages/*.deb; do dpkg-deb -x "$deb" "$out/packages/unpacked"; done
  fi
  ln -sf "$(realpath "$mods/maidroid/maidroid/models/maidroid.b3d")" "$characters/"
  ln -sf "$(realpath "$mods/3d_armor/3d_armor/models/3d_armor_character.b3d")" "$characters/"
  echo "$characters"
}
