#!/usr/bin/env bash
# The CPU and GPU backends against Cycles on every bundled scene (see
# tools/bench_device.py): frame times as ratios and visibility RMSE, one run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh" > /dev/null
export PYTHONPATH="$root/tools/lib${PYTHONPATH:+:$PYTHONPATH}"  # the tools package, assm_tools
exec /usr/bin/python3 "$root/tools/bench_device.py" "$@"
