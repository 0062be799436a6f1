#pragma once
// HSM pass (paper section 3).
//   inputs:  shadow map (R32F, power-of-two size)
//   outputs: HSM (RG32F mip chain: min and max depth over each texel's footprint)
#include "gl/handles.h"

namespace assm::render {

class HsmPass {
 public:
  HsmPass();
  void execute(const gl::Texture2D& shadow_map);
  const gl::Texture2D& hsm() const { return hsm_; }

 private:
  gl::Program program_;
  GLint u_level_;
  gl::Texture2D hsm_;
};

}  // namespace assm::render
