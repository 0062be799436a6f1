#!/usr/bin/env bash
# Renders the small Cycles references kept in tests/references/ (160x120,
# 512 spp, with and without shadows) for every bundled scene, or the scenes
# named (tools/make_references.sh light_point ...; "startup" is Blender's
# factory startup scene, with its world turned black). The tests compare
# against these; rerun after changing a scene.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/tests/references"
mkdir -p "$out"
samples="${SAMPLES:-512}"
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for blend in "$root"/blend_scenes/*.blend; do names+=("$(basename "$blend" .blend)"); done
  names+=(startup)
fi
for name in "${names[@]}"; do
  for mode in shadows no_shadows; do
    flag=""; [ "$mode" = no_shadows ] && flag="--no-shadows"
    if [ "$name" = startup ]; then
      scene=(--factory-startup); flag="$flag --black-world"
    else
      scene=("$root/blend_scenes/$name.blend")
    fi
    ASSM_ADDON=0 "$root/tools/blender" -b "${scene[@]}" --python "$root/tools/cycles_reference.py" -- \
      --out "$out/${name}_${mode}.exr" --samples "$samples" --resolution 160 120 $flag \
      | grep "cycles reference"
  done
done
