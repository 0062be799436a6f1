#!/usr/bin/env bash
# The native code under AddressSanitizer and UndefinedBehaviorSanitizer,
# built with ASSM_SANITIZE into build-sanitize/ (called by tools/test.sh):
#   1. the GL-free C++ tests (every *Test: geometry, contours, radial and
#      chain integration, the CPU passes of sections 3 to 5), leaks included;
#   2. the Python module on the bad-input and scene-API tests (every error
#      path of the bindings and the scene's validation), through Debian's
#      python3 with the sanitizer runtimes preloaded. Leak checking is off
#      there: CPython and Mesa keep allocations until exit by design, and
#      no suppression can tell them from the module's, since Debian's
#      python3.11 is stripped and every stack passes through its frames (a
#      suppression of "python3" hides all). The module's leaks are checked
#      by tests/python/test_resources.py instead.
# Any report fails (halt_on_error, no recovery). The GL tests stay out:
# Mesa's llvmpipe JIT would need suppressions of its own.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-sanitize"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DASSM_SANITIZE=ON -DASSM_WERROR=ON \
      -DPython_EXECUTABLE=/usr/bin/python3 > /dev/null
cmake --build "$build" -j"$(nproc)" --target assm_core_tests _native
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0" "$build/assm_core_tests" --gtest_brief=1
ASSM_ADDON_ROOT="$build/addon" ASAN_OPTIONS="halt_on_error=1:detect_leaks=0" \
  LD_PRELOAD="$(gcc -print-file-name=libasan.so) $(gcc -print-file-name=libubsan.so)" \
  /usr/bin/python3 -m pytest -q -p no:cacheprovider "$root/tests/python/test_bad_input.py" \
  "$root/tests/python/test_scene_api.py"
