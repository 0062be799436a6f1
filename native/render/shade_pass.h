#pragma once
// Shading pass: accumulates each light's Lambert contribution.
//   inputs:  G-buffer (position, normal, albedo), the light's v-buffer,
//            LightParams (UBO)
//   outputs: radiance (RGBA32F: rgb sum over lights, a coverage) and weights
//            (RG32F: sum of visibility x irradiance luminance, sum of
//            irradiance luminance; their ratio is the Visibility pass)
#include "gl/handles.h"

namespace assm::render {

class ShadePass {
 public:
  ShadePass();
  void clear(int width, int height);
  void accumulate(const gl::Texture2D& position, const gl::Texture2D& normal,
                  const gl::Texture2D& albedo, const gl::Texture2D& v_buffer);
  const gl::Texture2D& radiance() const { return radiance_; }
  const gl::Texture2D& weights() const { return weights_; }

 private:
  gl::Program program_;
  gl::Texture2D radiance_, weights_;
};

}  // namespace assm::render
