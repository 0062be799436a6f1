#!/usr/bin/env bash
# Both backends on random scenes (a check, not a test): what differs
# between the CPU and GPU backends, and between thread counts.
# Usage: tools/backends.sh [--first SEED] [--count N | --seeds A,B,...] [--tolerance T] [--no-gpu]
set -euo pipefail
exec "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/lib/python_tool.sh" backends "$@"
