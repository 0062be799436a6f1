#pragma once
// The receivers' window of one light view (core/shadow_fit.h), reduced on
// the GPU from the G-buffer and read back (20 bytes) for the CPU's fit.
//   inputs:  G-buffer position, FrameParams (UBO), the view's frustum
//   outputs: ReceiverWindow
#include "core/shadow_fit.h"
#include "gl/handles.h"

namespace assm::render {

class ReceiverWindowPass {
 public:
  ReceiverWindowPass();
  ReceiverWindow execute(const gl::Texture2D& position, const ShadowFrustum& view);

 private:
  gl::Program program_;
  GLint u_view_, u_ortho_, u_z_near_;
  gl::Buffer keys_;
};

}  // namespace assm::render
