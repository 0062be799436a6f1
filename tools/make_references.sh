#!/usr/bin/env bash
# Renders the small Cycles references kept in tests/references/ (160x120,
# 512 spp, with and without shadows) for every bundled scene. The tests
# compare against these; rerun after changing a scene.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/tests/references"
mkdir -p "$out"
samples="${SAMPLES:-512}"
for blend in "$root"/blend_scenes/*.blend; do
  name="$(basename "$blend" .blend)"
  for mode in shadows no_shadows; do
    flag=""; [ "$mode" = no_shadows ] && flag="--no-shadows"
    blender -b "$blend" --python "$root/tools/cycles_reference.py" -- \
      --out "$out/${name}_${mode}.exr" --samples "$samples" --resolution 160 120 $flag \
      | grep "cycles reference"
  done
done
