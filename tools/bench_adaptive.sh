#!/usr/bin/env bash
# Section 5's speed-ups on the bundled scenes and against light size, measured
# in one run (see tools/bench_adaptive.py).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh" > /dev/null
"$root/tools/blender" -b --factory-startup --python-exit-code 1 \
  --python "$root/tools/bench_adaptive.py" -- "$@" 2>&1 | grep --line-buffered -v "^Read blend\|^Blender quit\|^$"
