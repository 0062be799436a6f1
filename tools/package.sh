#!/usr/bin/env bash
# Builds dist/adaptive_ssm-VERSION-blender3.4.zip and -extension.zip (see tools/package.py).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/setup.sh" > /dev/null
exec /usr/bin/python3 "$root/tools/package.py" "$@"
