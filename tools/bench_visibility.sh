#!/usr/bin/env bash
# Visibility benchmark (not a test), every number measured in this one run:
#  1. CPU reference per penumbra pixel, contour method (SSM) against GBP06
#     over the same kernels, and GL visibility passes on synthetic scenes;
#  2. GL visibility-pass time of SSM, GBP06 and HARD on each bundled scene.
# Usage: tools/bench_visibility.sh [SHADOW_MAP_SIZE [WIDTH HEIGHT]]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh" > /dev/null
"$root/build/assm_bench_visibility"
"$root/tools/blender" -b --factory-startup --python "$root/tools/bench_visibility.py" -- "$@" 2>/dev/null \
  | grep -v -E "^(Blender|Read|Fra:|$)"
