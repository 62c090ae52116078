#!/usr/bin/env bash
# ctest's entry for the Blender add-on: runs tests/blender/test_addon.py in Debian's Blender,
# headless; skips (exit 77) with a message where Blender is not installed.
# Usage: tests/blender/run_blender_test.sh REPO CLI WORK [PICTURE.png]
set -euo pipefail
if ! command -v blender > /dev/null; then
  echo "skipped: blender is not installed (Debian: apt-get install blender)"
  exit 77
fi
repo=$1
status=0
blender --background --factory-startup --python-exit-code 1 --python "$repo/tests/blender/test_addon.py" -- "$@" || status=$?
exit "$status"
