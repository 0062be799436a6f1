#include "gl/program.h"

#include "gl/embedded_shaders.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace assm::gl {
namespace {

std::string raw_source(const std::string& name) {
  if (const char* dir = std::getenv("ASSM_SHADER_DIR"); dir && *dir) {
    std::ifstream in(std::string(dir) + "/" + name);
    if (in) {
      std::stringstream s;
      s << in.rdbuf();
      return s.str();
    }
  }
  const auto& table = embedded_shaders();
  auto it = table.find(name);
  if (it == table.end()) throw std::runtime_error("no embedded shader named '" + name + "'");
  return std::string(it->second);
}

std::string expand(const std::string& name, int depth) {
  if (depth > 8) throw std::runtime_error("shader include nesting too deep at '" + name + "'");
  std::istringstream in(raw_source(name));
  std::string out, line;
  while (std::getline(in, line)) {
    const auto pos = line.find("#include \"");
    if (pos != std::string::npos && line.find_first_not_of(" \t") == pos) {
      const auto start = pos + 10;
      const auto end = line.find('"', start);
      out += expand(line.substr(start, end - start), depth + 1);
    } else {
      out += line;
    }
    out += '\n';
  }
  return out;
}

thread_local Defines t_thread_defines;

Shader compile(GLenum stage, const std::string& file, const Defines& defines) {
  std::string src = "#version 450 core\n";
  for (const auto& [key, value] : t_thread_defines) src += "#define " + key + " " + value + "\n";
  for (const auto& [key, value] : defines) src += "#define " + key + " " + value + "\n";
  src += "#line 1\n" + shader_source(file);
  Shader shader(glCreateShader(stage));
  const char* ptr = src.c_str();
  glShaderSource(shader.id(), 1, &ptr, nullptr);
  glCompileShader(shader.id());
  GLint ok = 0;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
    glGetShaderInfoLog(shader.id(), len, nullptr, log.data());
    throw std::runtime_error("compiling " + file + " failed:\n" + log);
  }
  return shader;
}

Program link(std::initializer_list<const Shader*> shaders, const std::string& what) {
  Program program = Program::create();
  for (const Shader* s : shaders) glAttachShader(program.id(), s->id());
  glLinkProgram(program.id());
  for (const Shader* s : shaders) glDetachShader(program.id(), s->id());
  GLint ok = 0;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
    glGetProgramInfoLog(program.id(), len, nullptr, log.data());
    throw std::runtime_error("linking " + what + " failed:\n" + log);
  }
  return program;
}

}  // namespace

std::string shader_source(const std::string& name) { return expand(name, 0); }

void set_thread_defines(const Defines& defines) { t_thread_defines = defines; }

Program make_compute_program(const std::string& file, const Defines& defines) {
  const Shader cs = compile(GL_COMPUTE_SHADER, file, defines);
  return link({&cs}, file);
}

Program make_graphics_program(const std::string& vertex_file, const std::string& fragment_file,
                              const Defines& defines) {
  const Shader vs = compile(GL_VERTEX_SHADER, vertex_file, defines);
  const Shader fs = compile(GL_FRAGMENT_SHADER, fragment_file, defines);
  return link({&vs, &fs}, vertex_file + " + " + fragment_file);
}

}  // namespace assm::gl
