#pragma once
#include <map>
#include <string>
#include <string_view>

namespace assm::gl {
// Every file of native/shaders, by file name (generated at build time).
const std::map<std::string, std::string_view>& embedded_shaders();
}  // namespace assm::gl
