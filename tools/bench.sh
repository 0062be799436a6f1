#!/usr/bin/env bash
# Scaling sweeps of the shadow methods, measured in one run (tools/bench.py --help).
# On a GPU machine the same command runs the same sweeps.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh" > /dev/null
export PYTHONPATH="$root/build/addon${PYTHONPATH:+:$PYTHONPATH}"  # the module the build staged
exec /usr/bin/python3 "$root/tools/bench.py" "$@"
