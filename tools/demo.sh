#!/usr/bin/env bash
# README command one: set-up, then render blend_scenes/default.blend with this
# engine and with Cycles (cached by scene content), and write out/demo/ with
# both images and a difference heat map; prints render times and the error.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
"$root/tools/setup.sh"

scene="$root/blend_scenes/default.blend"
out="$root/out/demo"
cache="$root/out/cache"
samples="${CYCLES_SAMPLES:-256}"
mkdir -p "$out" "$cache"
rm -f "$out"/ours_*.exr

# The engine's defaults: method 'ADAPTIVE' (the paper's full method) with
# 2048^2 maps fitted to the view, on the device AUTO picks (the CPU backend
# where GL is llvmpipe), and hard shadows from the light centre as the baseline.
render() {  # method shadow_map_size
  echo "== Adaptive Soft Shadows render of $(basename "$scene"), method $1 =="
  "$root/tools/blender" -b "$scene" -E ADAPTIVE_SSM \
    --python-expr "import bpy; s = bpy.context.scene.adaptive_ssm; s.method = '$1'; s.shadow_map_size = $2; s.stats_path = r'$out/stats_$1.json'" \
    -o "$out/ours_$1_" -F OPEN_EXR_MULTILAYER -f 1 > "$out/ours_$1.log" 2>&1 \
    || { cat "$out/ours_$1.log"; exit 1; }
}
render ADAPTIVE 2048
render HARD 2048

key="$(cat "$scene" "$root/tools/cycles_reference.py" "$root/tools/lib/assm_tools/render_setup.py" | sha256sum | cut -c1-16)"
for mode in shadows no_shadows; do
  ref="$cache/default_${key}_${samples}_${mode}.exr"
  if [ ! -f "$ref" ]; then
    echo "== Cycles reference ($samples spp, $mode): rendering once, then cached =="
    flag=""; [ "$mode" = no_shadows ] && flag="--no-shadows"
    start=$(date +%s.%N)
    ASSM_ADDON=0 "$root/tools/blender" -b "$scene" --python "$root/tools/cycles_reference.py" -- \
      --out "$ref.tmp.exr" --samples "$samples" $flag > "$out/cycles_$mode.log" 2>&1 \
      || { cat "$out/cycles_$mode.log"; exit 1; }
    end=$(date +%s.%N)
    echo "{\"seconds\": $(echo "$end - $start" | bc), \"samples\": $samples}" > "$ref.json"
    mv "$ref.tmp.exr" "$ref"
  fi
done

export PYTHONPATH="$root/tools/lib${PYTHONPATH:+:$PYTHONPATH}"  # the tools package, assm_tools
for method in ADAPTIVE HARD; do
  /usr/bin/python3 "$root/tools/demo_report.py" --ours "$out/ours_${method}_0001.exr" \
    --stats "$out/stats_$method.json" --cycles "$cache/default_${key}_${samples}_shadows.exr" \
    --cycles-unshadowed "$cache/default_${key}_${samples}_no_shadows.exr" --out "$out" --name "$method"
done
