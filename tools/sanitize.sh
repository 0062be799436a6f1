#!/usr/bin/env bash
# The native core and the CPU backend under AddressSanitizer and
# UndefinedBehaviorSanitizer: builds the GL-free C++ tests (every *Test:
# geometry, contours, radial and chain integration, the CPU passes of
# sections 3 to 5) with ASSM_SANITIZE into build-sanitize/ and runs them;
# any report fails (halt_on_error, no recovery). Called by tools/test.sh.
# The GL tests and the Python module are not run under it: Mesa's llvmpipe
# JIT and EGL allocations would need suppressions of their own.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-sanitize"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DASSM_SANITIZE=ON -DASSM_WERROR=ON \
      -DPython_EXECUTABLE=/usr/bin/python3 > /dev/null
cmake --build "$build" -j"$(nproc)" --target assm_core_tests
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
"$build/assm_core_tests" --gtest_brief=1
