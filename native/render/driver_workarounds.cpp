#include "render/driver_workarounds.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <string_view>

namespace assm::render {
namespace {

std::string lower(const char* s) {
  std::string r(s ? s : "");
  std::transform(r.begin(), r.end(), r.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return r;
}

bool disabled(std::string_view name) {
  const char* env = std::getenv("ASSM_DISABLE_WORKAROUNDS");
  std::string_view list = env ? env : "";
  while (!list.empty()) {
    const size_t comma = list.find(',');
    if (list.substr(0, comma) == name) return true;
    list = comma == std::string_view::npos ? std::string_view() : list.substr(comma + 1);
  }
  return false;
}

}  // namespace

bool is_software_rasteriser(const char* gl_renderer) {
  const std::string r = lower(gl_renderer);
  for (const char* name : {"llvmpipe", "softpipe", "swrast"})
    if (r.find(name) != std::string::npos) return true;
  return false;
}

DriverWorkarounds driver_workarounds(const char* gl_renderer) {
  DriverWorkarounds w;
  const bool llvmpipe = lower(gl_renderer).find("llvmpipe") != std::string::npos;
  w.constant_level_fetch = llvmpipe && !disabled("llvmpipe-texel-fetch-level");
  w.loop_budget = llvmpipe && !disabled("llvmpipe-loop-limit");
  w.no_timer_queries = llvmpipe && !disabled("llvmpipe-timer-query");
  return w;
}

gl::Defines DriverWorkarounds::defines() const {
  gl::Defines d;
  if (constant_level_fetch) d.emplace_back("ASSM_WORKAROUND_CONSTANT_LEVEL_FETCH", "1");
  return d;
}

std::vector<std::string> DriverWorkarounds::names() const {
  std::vector<std::string> n;
  if (constant_level_fetch) n.push_back("llvmpipe-texel-fetch-level");
  if (loop_budget) n.push_back("llvmpipe-loop-limit");
  if (no_timer_queries) n.push_back("llvmpipe-timer-query");
  return n;
}

}  // namespace assm::render
