# Sourced by the benchmarks that score 0 A.D.'s characters (real_animals.sh, real_characters.sh).
# Debian's 0ad-data (1.38 GB, CC-BY-SA 3.0, Wildfire Games) holds the game's art in one zip;
# the .deb is downloaded once (installing it would pull in the whole game) and only the zip is
# unpacked. Nothing is copied into the project.

# zero_ad_zip DIR: the path of public.zip under DIR/package, downloading and unpacking it first.
zero_ad_zip() {
  local zip=$1/package/usr/share/games/0ad/mods/public/public.zip
  if [[ ! -f $zip ]]; then
    mkdir -p "$1/package"
    (cd "$1/package" && apt-get download 0ad-data) >&2
    dpkg-deb --fsys-tarfile "$1"/package/0ad-data_*.deb | tar -x -C "$1/package" ./usr/share/games/0ad/mods/public/public.zip
  fi
  echo "$zip"
}

# zero_ad_character ZIP DIR NAME MESH CLIP [SKELETON]: DIR/characters/NAME/NAME.pmd, a copy of
# the mesh art/meshes/skeletal/MESH.dae.cached.pmd, beside NAME_clip.psa, the animation
# art/animation/CLIP.dae.cached.psa (a PMD plays the .psa files named after it,
# io/zero_ad_io.h), and with SKELETON, NAME.skeleton.xml, a copy of art/skeletons/SKELETON.xml
# that names the mesh's bones. Prints the .pmd's path.
zero_ad_character() {
  local zip=$1 dir=$2 name=$3 mesh=art/meshes/skeletal/$4.dae.cached.pmd clip=art/animation/$5.dae.cached.psa skeleton=${6:-}
  local files=("$mesh" "$clip")
  [[ -z $skeleton ]] || files+=("art/skeletons/$skeleton.xml")
  unzip -o -q "$zip" "${files[@]}" -d "$dir"
  mkdir -p "$dir/characters/$name"
  cp "$dir/$mesh" "$dir/characters/$name/$name.pmd"
  cp "$dir/$clip" "$dir/characters/$name/${name}_clip.psa"
  [[ -z $skeleton ]] || cp "$dir/art/skeletons/$skeleton.xml" "$dir/characters/$name/$name.skeleton.xml"
  echo "$dir/characters/$name/$name.pmd"
}

# zero_ad_people ZIP DIR [SKELETON]: the real-character benchmarks' three people, picked before
# any was scored (a man, a woman and a soldier, each with a clip of work or fighting rather than
# a walk), one .pmd path a line.
zero_ad_people() {
  zero_ad_character "$1" "$2" citizen_build new/m_tunic_short biped/citizen/build "${3:-}"
  zero_ad_character "$1" "$2" woman_berries new/f_dress biped/gatherer/gather_berries "${3:-}"
  zero_ad_character "$1" "$2" swordsman new/m_armor_tunic_long biped/infantry/swordsman/attack_melee_2h_01 "${3:-}"
}
