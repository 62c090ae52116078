#!/usr/bin/env bash
# Issue 42: the Debian packages. Runs `cpack -G DEB` on the build, checks each package's name
# and dependencies (LibTorch's only in skinpose-training's), unpacks them with `dpkg-deb -x`
# into a temporary root, without installing anything on the machine, and runs
# `skinpose --version` and a transfer from there.
# Usage: tests/install/deb_test.sh BUILD_DIR WORK VERSION
set -euo pipefail
build_dir=$1 work=$2 version=$3
fail() { echo "deb test: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"
(cd "$build_dir" && cpack -G DEB -B "$work/packages" > "$work/cpack.log") || { tail -20 "$work/cpack.log"; fail "cpack -G DEB failed"; }
for package in skinpose skinpose-dev skinpose-training; do
  deb=$work/packages/${package}_${version}_amd64.deb
  [[ -f $deb ]] || fail "no $(basename "$deb") (cpack wrote: $(cd "$work/packages" && ls ./*.deb | tr '\n' ' '))"
  [[ $(dpkg-deb -f "$deb" Package) == "$package" && $(dpkg-deb -f "$deb" Version) == "$version" ]] || fail "$deb: wrong Package or Version field"
  dpkg-deb -x "$deb" "$work/root"
done
depends=$(dpkg-deb -f "$work/packages/skinpose_${version}_amd64.deb" Depends)
training_depends=$(dpkg-deb -f "$work/packages/skinpose-training_${version}_amd64.deb" Depends)
[[ $depends != *libtorch* ]] || fail "skinpose depends on LibTorch: $depends"
[[ $depends == *libassimp* && $depends == *libopenblas0-pthread* ]] || fail "skinpose's Depends lacks its libraries: $depends"
[[ $training_depends == *libtorch* && $training_depends == *"skinpose (= $version)"* ]] || fail "skinpose-training's Depends: $training_depends"
echo "deb test: skinpose Depends: $depends"

root=$work/root
cd "$work"
unset SKINPOSE_MODEL
"$root/usr/bin/skinpose" --version > version.txt
grep -qx "skinpose $version" version.txt || fail "skinpose --version: $(head -1 version.txt)"
grep -qx "model: $root/usr/share/skinpose/models/skinpose.pt" version.txt || fail "the unpacked skinpose uses another model: $(grep model: version.txt)"
examples=$root/usr/share/skinpose/examples/bodies
"$root/usr/bin/skinpose" transfer --source "$examples/body_2.ply" --reference "$examples/pose_3.ply" -o result.ply > transfer.log
[[ -s result.ply ]] || fail "the unpacked skinpose transfer wrote nothing"
"$root/usr/bin/skinpose-networks" --version | grep -qx "skinpose $version" || fail "the unpacked skinpose-networks --version"
echo "deb test: $(cd packages && ls ./*.deb | tr '\n' ' ')unpacked and ran from $root"
