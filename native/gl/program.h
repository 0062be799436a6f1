#pragma once
// Shader programs built from the embedded GLSL files. `#include "x"` lines
// are resolved from the same table (so the C++/GLSL shared header is one
// file), and options become a prepended #define block. ASSM_SHADER_DIR, when
// set, makes files be read from that folder instead (quick iteration).
#include "gl/handles.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace assm::gl {

using Defines = std::vector<std::pair<std::string, std::string>>;

// #defines prepended to every shader built on the calling thread (each
// render thread owns one GL context): the driver workarounds of that
// context (render/driver_workarounds.h). Set before building programs.
void set_thread_defines(const Defines& defines);

// The source of one shader file with includes expanded; throws if missing.
std::string shader_source(const std::string& name);

Program make_compute_program(const std::string& file, const Defines& defines = {});
Program make_graphics_program(const std::string& vertex_file, const std::string& fragment_file,
                              const Defines& defines = {});

// One compute file built per value of one define (e.g. a pass per shadow
// method), each compiled on first use.
class ComputeVariants {
 public:
  ComputeVariants(std::string file, std::string define) : file_(std::move(file)), define_(std::move(define)) {}
  const Program& get(int value) {
    auto it = programs_.find(value);
    if (it == programs_.end())
      it = programs_.emplace(value, make_compute_program(file_, {{define_, std::to_string(value)}})).first;
    return it->second;
  }

 private:
  std::string file_, define_;
  std::map<int, Program> programs_;
};

}  // namespace assm::gl
