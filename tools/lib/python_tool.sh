#!/usr/bin/env bash
# Runs tools/NAME.py with Debian's Python after tools/setup.sh, with the
# tools' package (tools/lib/assm_tools) and the built add-on (build/addon,
# whose native module lists the engine's methods) importable:
#   tools/lib/python_tool.sh NAME [ARGS...]
# The tools' wrappers (compare.sh, stability.sh, bench_device.sh) exec it;
# each script's argparse checks its arguments and prints its usage.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
name="$1"
shift
"$root/tools/setup.sh" > /dev/null
export PYTHONPATH="$root/tools/lib:$root/build/addon${PYTHONPATH:+:$PYTHONPATH}"
exec /usr/bin/python3 "$root/tools/$name.py" "$@"
