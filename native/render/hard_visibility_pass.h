#pragma once
// Hard-shadow visibility pass (method HARD): one shadow-map test per pixel.
//   inputs:  G-buffer position, normal and facet, shadow map, LightParams (UBO)
//   outputs: v-buffer (R32F visibility factor in {0, 1} per pixel)
#include "gl/handles.h"

namespace assm::render {

class HardVisibilityPass {
 public:
  HardVisibilityPass();
  // Before a light's first map: visibility 1 everywhere.
  void clear(int width, int height);
  // Writes the pixels this map owns (every one, or a cube face's).
  void execute(const gl::Texture2D& position, const gl::Texture2D& normal, const gl::Texture2D& facet,
               const gl::Texture2D& shadow_map);
  const gl::Texture2D& v_buffer() const { return v_buffer_; }

 private:
  gl::Program program_;
  gl::Texture2D v_buffer_;
};

// Dispatches a 2D compute grid covering width x height pixels.
void dispatch_pixels(int width, int height);

}  // namespace assm::render
