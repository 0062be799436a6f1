#!/usr/bin/env bash
# Compares this engine's methods with Cycles and EEVEE on one scene:
#   tools/compare.sh SCENE.blend OUTDIR [--scale 50] [--shadow-map-size 512] [--cycles-samples 16,64,256] ...
# writes OUTDIR/metrics.json and OUTDIR/report.html (tools/compare.py --help).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exec "$root/tools/lib/python_tool.sh" compare "$@"
