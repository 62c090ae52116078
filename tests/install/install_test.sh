#!/usr/bin/env bash
# Issue 42: skinpose installed as a user installs it. Installs the build to a prefix, moves
# the prefix elsewhere (nothing may point back into the source or build tree), then from there:
# builds examples/cpp against the CMake package and a small program against skinpose.pc, runs
# both on a bundled example, runs the installed `skinpose` and the installed Python module
# from another directory with the source and build trees hidden (an empty tmpfs over each, in
# a mount namespace of its own, where the kernel allows one), and installs the add-on's zip
# through Blender's own installer.
# Usage: tests/install/install_test.sh SOURCE_DIR BUILD_DIR WORK VERSION PYTHON
set -euo pipefail
source_dir=$1 build_dir=$2 work=$3 version=$4 python=$5
fail() { echo "install test: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/installed" > "$work/install.log"
moved=$(mktemp -d)
trap 'rm -rf "$moved"' EXIT
mv "$work/installed" "$moved/prefix"  # relocated, out of the build tree: every look-up must be relative to the prefix
prefix=$moved/prefix share=$moved/prefix/share/skinpose
for file in bin/skinpose bin/skinpose-networks include/skinpose/skinpose.h include/skinpose/version.h lib/cmake/skinpose/skinposeConfig.cmake \
            lib/pkgconfig/skinpose.pc share/skinpose/models/skinpose.pt share/skinpose/web/index.html share/skinpose/examples/bodies/body_1.ply \
            share/skinpose/blender/skinpose_addon.zip share/doc/skinpose/CHANGELOG.md; do
  [[ -e $prefix/$file ]] || fail "$file is not installed"
done
module_dir=$(find "$prefix/lib" -path '*/dist-packages/skinpose*.so' -printf '%h\n' | head -1)
[[ -n $module_dir ]] || fail "the Python module is not installed under $prefix/lib/python3.X/dist-packages"
body=$share/examples/bodies/body_1.ply pose=$share/examples/bodies/pose_1.ply
cd "$work"
unset SKINPOSE_MODEL

# Runs "$@" in $moved with the source and build trees hidden, where the kernel lets us.
without_trees() {
  if unshare --user --map-root-user --mount true 2> /dev/null; then
    (cd "$moved" && unshare --user --map-root-user --mount bash -c 'mount -t tmpfs none "$1" && mount -t tmpfs none "$2" && shift 2 && exec "$@"' \
      hide "$build_dir" "$source_dir" "$@")
  else
    (cd "$moved" && "$@")
  fi
}
if unshare --user --map-root-user --mount true 2> /dev/null; then
  echo "install test: the source and build trees are hidden while the installed skinpose runs"
else
  echo "install test: no mount namespace here, so the installed skinpose runs beside the source and build trees"
fi

# The installed binary finds its own model and page, and transfers.
without_trees "$prefix/bin/skinpose" --version > version.txt
grep -qx "skinpose $version" version.txt || fail "skinpose --version: $(head -1 version.txt), expected skinpose $version"
grep -qx "model: $share/models/skinpose.pt" version.txt || fail "the installed skinpose uses another model: $(grep model: version.txt)"
grep -qx "page: $share/web/index.html" version.txt || fail "the installed skinpose shows another page: $(grep page: version.txt)"
without_trees "$prefix/bin/skinpose" transfer --source "$body" --reference "$pose" -o "$moved/cli_result.obj" > cli.log
[[ -s $moved/cli_result.obj ]] || fail "the installed skinpose transfer wrote nothing"

# examples/cpp against the CMake package.
cmake -S "$source_dir/examples/cpp" -B example -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" > example_configure.log ||
  { cat example_configure.log; fail "examples/cpp does not configure against the installed package"; }
cmake --build example > example_build.log || { tail -30 example_build.log; fail "examples/cpp does not build"; }
./example/pose_like "$body" "$pose" example_result.obj > example.log || { cat example.log; fail "examples/cpp's pose_like failed"; }
grep -q "skinpose $version: " example.log || fail "pose_like printed: $(cat example.log)"
cmp -s <(grep '^v ' "$moved/cli_result.obj") <(grep '^v ' example_result.obj) || fail "pose_like's result differs from the installed skinpose transfer's"

# The training component brings LibTorch's targets (configured only: building against LibTorch is slow).
mkdir -p training && cat > training/CMakeLists.txt <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(uses_training LANGUAGES CXX)
find_package(skinpose CONFIG REQUIRED COMPONENTS training)
if(NOT TARGET skinpose::training OR NOT TARGET torch)
  message(FATAL_ERROR "COMPONENTS training gave no skinpose::training")
endif()
CMAKE
cmake -S training -B training/build -DCMAKE_PREFIX_PATH="$prefix" > training.log 2>&1 || { tail -20 training.log; fail "find_package(skinpose COMPONENTS training)"; }

# A program built with pkg-config alone.
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
[[ $(pkg-config --modversion skinpose) == "$version" ]] || fail "skinpose.pc's version is $(pkg-config --modversion skinpose)"
[[ $(pkg-config --variable=model skinpose) -ef $share/models/skinpose.pt ]] || fail "skinpose.pc's model is $(pkg-config --variable=model skinpose)"
cat > count_vertices.cpp <<'CPP'
#include <cstdio>
#include <skinpose/skinpose.h>
int main(int, char** argv) { std::printf("%d\n", skinpose::read_mesh(argv[1]).vertex_count()); }
CPP
# shellcheck disable=SC2046  # pkg-config's flags are words
g++ -O0 count_vertices.cpp -o count_vertices $(pkg-config --cflags --libs skinpose) || fail "a program does not build with pkg-config's flags"
[[ $(./count_vertices "$body") -gt 0 ]] || fail "the pkg-config program read no vertices"

# The installed Python module, with its own model.
without_trees env PYTHONPATH="$module_dir" "$python" - "$version" "$share" "$body" <<'PY' || fail "the installed Python module"
import os, sys
import skinpose
version, share, body = sys.argv[1:]
assert skinpose.__version__ == version, skinpose.__version__
assert skinpose.shipped_model_path() == os.path.join(share, "models", "skinpose.pt"), skinpose.shipped_model_path()
mesh = skinpose.load_mesh(body)
rig = skinpose.Model().rig(mesh.vertices, mesh.faces)
assert rig.joints.shape == (24, 3), rig.joints.shape
PY

# The add-on's zip, through Blender's own installer.
if command -v blender > /dev/null; then
  BLENDER_USER_SCRIPTS=$work/blender_user blender --background --factory-startup --python-exit-code 1 \
    --python "$source_dir/tests/blender/test_addon_zip.py" -- "$share/blender/skinpose_addon.zip" "$module_dir" "$body" > blender.log 2>&1 ||
    { tail -30 blender.log; fail "the add-on's zip in Blender"; }
  grep "installed from its zip" blender.log
else
  echo "install test: blender is not installed, so the add-on's zip was not installed in it"
fi
echo "install test: $prefix works from anywhere (skinpose $version)"
