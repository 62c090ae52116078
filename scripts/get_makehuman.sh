#!/usr/bin/env bash
# Fetches MakeHuman's CC0 data, exactly the files skinpose's readers and tests use, from
# MakeHuman's public repositories at pinned commits, into DIR (default $SKINPOSE_MAKEHUMAN,
# else ../shared/data/makehuman): the folder that `generate`, `train` and the generator's tests
# read. Every file is checked against scripts/makehuman_files.tsv (its repository, commit,
# upstream path and SHA-256), and targets and rig weights are gzipped (gzip -9 -n) as the data
# folder has them. A file already there with the right checksum is kept.
#   SKINPOSE_MAKEHUMAN_SOURCE=DIR  read DIR/<repository>/<upstream path> instead of fetching
#                                  (a local copy laid out like upstream; the tests use one)
#   SKINPOSE_MAKEHUMAN_FILES=TSV   another list of files (default scripts/makehuman_files.tsv)
# Each failure is one line naming the file (offline, a checksum mismatch, a missing file);
# the folder is then left without that file, never with a bad one.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-${SKINPOSE_MAKEHUMAN:-$here/../../shared/data/makehuman}}
list=${SKINPOSE_MAKEHUMAN_FILES:-$here/makehuman_files.tsv}
source_dir=${SKINPOSE_MAKEHUMAN_SOURCE:-}
raw_host=https://raw.githubusercontent.com

fail() { echo "get_makehuman: $*" >&2; exit 1; }
[[ -f $list ]] || fail "$list: no such file (the list of MakeHuman's files)"
command -v sha256sum > /dev/null || fail "sha256sum not found (coreutils)"

# One upstream file to PATH: copied from the local source, else downloaded.
fetch() {
  local repository=$1 commit=$2 upstream=$3 to=$4
  if [[ -n $source_dir ]]; then
    [[ -f $source_dir/$repository/$upstream ]] || return 2
    cp "$source_dir/$repository/$upstream" "$to"
  elif command -v curl > /dev/null; then
    curl -fsSL --retry 2 -o "$to" "$raw_host/$repository/$commit/$upstream" 2> /dev/null || return 3
  else
    python3 -c 'import sys, urllib.request; open(sys.argv[2], "wb").write(urllib.request.urlopen(sys.argv[1], timeout=60).read())' \
      "$raw_host/$repository/$commit/$upstream" "$to" 2> /dev/null || return 3
  fi
}

mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fetched=0 kept=0
while IFS=$'\t' read -r path repository commit upstream gzip sha; do
  [[ -z $path || $path == \#* ]] && continue
  target=$out/$path
  if [[ -f $target ]] && [[ $(sha256sum < "$target" | cut -d' ' -f1) == "$sha" ]]; then
    kept=$((kept + 1))
    continue
  fi
  status=0
  fetch "$repository" "$commit" "$upstream" "$work/file" || status=$?
  case $status in
    0) ;;
    2) fail "$path: missing from $source_dir/$repository/$upstream" ;;
    *) fail "$path: cannot fetch $repository@${commit:0:8}:$upstream (offline? set SKINPOSE_MAKEHUMAN_SOURCE to a local copy)" ;;
  esac
  if [[ $gzip == 1 ]]; then gzip -9 -n -c "$work/file" > "$work/file.gz" && mv "$work/file.gz" "$work/file"; fi
  got=$(sha256sum < "$work/file" | cut -d' ' -f1)
  [[ $got == "$sha" ]] || fail "$path: checksum mismatch (sha256 $got, expected $sha, from $repository@${commit:0:8}:$upstream)"
  mkdir -p "$(dirname "$target")"
  mv "$work/file" "$target.part" && mv "$target.part" "$target"  # never half a file under the real name
  fetched=$((fetched + 1))
done < "$list"
echo "get_makehuman: $out: $fetched files fetched, $kept already there and checked$([[ -n $source_dir ]] && echo " (from $source_dir)")"
