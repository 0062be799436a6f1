#pragma once
// Driver facts the renderer acts on, chosen from the GL renderer string and
// kept apart from the algorithm (as Magnum's list of driver workarounds).
#include <algorithm>
#include <cctype>
#include <string>

namespace assm::render {

// Mesa's software rasterisers. Their compute shaders run the visibility
// loops 10 to 125 times slower than the same C++ on one core, so the AUTO
// device runs the per-pixel stages on the CPU there (native/cpu).
inline bool is_software_rasteriser(const char* gl_renderer) {
  if (!gl_renderer) return false;
  std::string r(gl_renderer);
  std::transform(r.begin(), r.end(), r.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  for (const char* name : {"llvmpipe", "softpipe", "swrast"})
    if (r.find(name) != std::string::npos) return true;
  return false;
}

}  // namespace assm::render
