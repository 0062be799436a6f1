#!/usr/bin/env bash
# README command two: set-up, then the whole suite.
#   1. C++ (GoogleTest via CTest): *Test need no GL, *GLTest need EGL
#   2. Python (pytest) on the native module with Debian's /usr/bin/python3
#   3. Inside Blender (blender -b): the addon, every bundled scene, Cycles
#   4. Under ASan and UBSan (tools/sanitize.sh): the GL-free C++ tests, and
#      the Python module on the bad-input and scene-API tests
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
"$root/tools/setup.sh"

echo "== C++ tests (CTest) =="
ctest --test-dir "$root/build" --output-on-failure -j2

echo "== Python tests (pytest, /usr/bin/python3) =="
/usr/bin/python3 -m pytest -q -p no:cacheprovider "$root/tests/python"

echo "== Blender tests (blender -b) =="
"$root/tools/blender" -b --factory-startup --python-exit-code 1 \
  --python "$root/tests/blender/run_tests.py" -- -s

echo "== Native code under AddressSanitizer and UndefinedBehaviorSanitizer =="
"$root/tools/sanitize.sh"
echo "== all tests passed =="
