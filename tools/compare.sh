#!/usr/bin/env bash
# Compares this engine's methods with Cycles and EEVEE on one scene:
#   tools/compare.sh SCENE.blend OUTDIR [--scale 50] [--shadow-map-size 512] [--cycles-samples 16,64,256] ...
# writes OUTDIR/metrics.json and OUTDIR/report.html (tools/compare.py --help).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ $# -lt 2 ]; then
  echo "usage: tools/compare.sh SCENE.blend OUTDIR [options: tools/compare.py --help]" >&2
  exit 2
fi
"$root/tools/setup.sh" > /dev/null
export PYTHONPATH="$root/tools/lib${PYTHONPATH:+:$PYTHONPATH}"  # the tools package, assm_tools
exec /usr/bin/python3 "$root/tools/compare.py" "$@"
