#!/usr/bin/env bash
# The CPU and GPU backends against Cycles on every bundled scene (see
# tools/bench_device.py): frame times as ratios and visibility RMSE, one run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exec "$root/tools/lib/python_tool.sh" bench_device "$@"
