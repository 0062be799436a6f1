#pragma once
#include "core/frame_control.h"
// Soft-shadow visibility pass over the packed penumbra pixels: SSM (paper
// sections 3-4), ADAPTIVE (section 5.1), GBP06 or PCSS; section 6's third
// pass with indirect dispatches, scattering each result to its pixel.
//   inputs:  G-buffer position and normal, shadow map, HSM, LightParams
//            (UBO), the PenumbraList from PenumbraSelectionPass
//   outputs: the v-buffer of VisibilityBuffers at the selected pixels
#include "gl/handles.h"
#include "gl/program.h"
#include "render/penumbra_selection_pass.h"


namespace assm::render {

class SoftVisibilityPass {
 public:
  // `method` is ASSM_METHOD_SSM, _GBP06, _PCSS or _ADAPTIVE.
  void execute(int method, const gl::Texture2D& position, const gl::Texture2D& normal, const gl::Texture2D& facet,
               const gl::Texture2D& shadow_map, const gl::Texture2D& hsm, const PenumbraList& list,
               VisibilityBuffers& buffers, const FrameToken& token = FrameToken());
  // Dispatches the last execute() needed (see soft_visibility.comp).
  int passes() const { return passes_; }
  // With the llvmpipe-loop-limit workaround (render/driver_workarounds.h)
  // the kernel walks stop after kBudget iterations and resume; without it
  // one dispatch runs them whole.
  void set_loop_budget(bool on) { budget_ = on ? kBudget : 1 << 30; }

  // Loop iterations one invocation may spend per dispatch: Mesa llvmpipe
  // stops an invocation's loops after 65535 iterations in all, and its 8
  // SIMD lanes run each loop as long as the slowest, so a lane's share is
  // kept well below 65535 / 8.
  static constexpr int kBudget = 1500;
  static constexpr int kMaxPasses = 100000;
  int budget_ = kBudget;

 private:
  gl::ComputeVariants programs_{"soft_visibility.comp", "ASSM_METHOD"};
  gl::Buffer unfinished_;
  int passes_ = 0;
};

}  // namespace assm::render
