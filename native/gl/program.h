#pragma once
// Shader programs built from the embedded GLSL files. `#include "x"` lines
// are resolved from the same table (so the C++/GLSL shared header is one
// file), and options become a prepended #define block. ASSM_SHADER_DIR, when
// set, makes files be read from that folder instead (quick iteration).
#include "gl/handles.h"

#include <string>
#include <utility>
#include <vector>

namespace assm::gl {

using Defines = std::vector<std::pair<std::string, std::string>>;

// The source of one shader file with includes expanded; throws if missing.
std::string shader_source(const std::string& name);

Program make_compute_program(const std::string& file, const Defines& defines = {});
Program make_graphics_program(const std::string& vertex_file, const std::string& fragment_file,
                              const Defines& defines = {});

}  // namespace assm::gl
