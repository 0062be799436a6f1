// adaptive_ssm._cpu: which x86-64 levels this CPU runs, for the add-on's
// choice of the native module's build (addon/adaptive_ssm/native_builds.py).
// Apart from _native so that it registers no types: Python loads it beside
// whichever build it then picks. GCC's check reads CPUID itself, and for
// AVX and AVX-512 whether the OS saves their registers (/proc/cpuinfo may
// leave flags out under a hypervisor: one showed no LZCNT that CPUID had).
#include <pybind11/pybind11.h>

#include <string>

namespace {

bool supports(const std::string& level) {
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
  if (level == "x86-64") return true;
  if (level == "x86-64-v2") return __builtin_cpu_supports("x86-64-v2");
  if (level == "x86-64-v3") return __builtin_cpu_supports("x86-64-v3");
  if (level == "x86-64-v4") return __builtin_cpu_supports("x86-64-v4");
#else
  (void)level;
#endif
  return false;
}

}  // namespace

PYBIND11_MODULE(_cpu, m) {
  m.doc() = "The x86-64 levels this CPU runs";
  m.def("supports", &supports, pybind11::arg("level"),
        "Whether this CPU runs code built for the x86-64 level (x86-64, x86-64-v2, x86-64-v3, x86-64-v4)");
}
