#!/usr/bin/env bash
# Temporal stability of the Visibility pass under a one-pixel camera pan and a
# slow light move, against HARD, Cycles and EEVEE:
#   tools/stability.sh SCENE [OUTDIR] [--frames 5] [--resolution 256] [--engines ...]
# writes OUTDIR/metrics.json, stability.png and worst_pair.png
# (tools/stability.py --help).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exec "$root/tools/lib/python_tool.sh" stability "$@"
