#pragma once
// Driver facts the renderer acts on, chosen from the GL renderer string and
// kept apart from the algorithm (as Magnum's list of driver workarounds in
// src/Magnum/GL/Implementation/driverSpecific.cpp). Each workaround has a
// name; ASSM_DISABLE_WORKAROUNDS="name,name" turns listed ones off.
#include "gl/program.h"

#include <string>
#include <vector>

namespace assm::render {

struct DriverWorkarounds {
  // llvmpipe-texel-fetch-level: texelFetch with a level that differs
  // between neighbouring invocations reads wrong texels (its SIMD lanes seem
  // to share one level), so the HSM is read through a switch of constant
  // levels (receiver.glsl hsm_fetch).
  bool constant_level_fetch = false;
  // llvmpipe-loop-limit: llvmpipe stops every loop of an invocation after
  // 65535 iterations in all (LP_MAX_TGSI_LOOP_ITERATIONS), so the kernel
  // walks stop after a budget and resume in the next dispatch
  // (soft_visibility.comp); elsewhere one dispatch runs them whole.
  bool loop_budget = false;
  // llvmpipe-timer-query: llvmpipe's GL_TIME_ELAPSED queries do not time
  // compute dispatches (1e-6 ms for a full-screen pass) and its first query
  // spans the process's life, so the renderer issues none and reports no
  // gpu_ms there (stage_ms, wall times, is what a stage costs on it).
  bool no_timer_queries = false;

  // The GLSL #defines the workarounds need, prepended to every shader.
  gl::Defines defines() const;
  std::vector<std::string> names() const;
};

// The workarounds for the driver that reports `gl_renderer`.
DriverWorkarounds driver_workarounds(const char* gl_renderer);

// Mesa's software rasterisers (llvmpipe, softpipe, swrast). Their compute
// shaders run the visibility loops 10 to 125 times slower than the same C++
// on one core, so the AUTO device runs the per-pixel stages on the CPU
// there (native/cpu): not a workaround, a choice of backend.
bool is_software_rasteriser(const char* gl_renderer);

}  // namespace assm::render
