#pragma once
// Move-only RAII handles for GL objects (after magnum's GL::Buffer): copy is
// deleted, move transfers ownership, the destructor deletes only what it owns.
// All of them must be created and destroyed on the render thread.
#include <epoxy/gl.h>

#include <utility>

namespace assm::gl {

template <class Traits>
class Handle {
 public:
  Handle() = default;
  static Handle create() { return Handle(Traits::create()); }
  explicit Handle(GLuint id) noexcept : id_(id) {}
  ~Handle() { reset(); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GLuint id() const noexcept { return id_; }
  explicit operator bool() const noexcept { return id_ != 0; }
  void reset() noexcept {
    if (id_) Traits::destroy(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

struct BufferTraits {
  static GLuint create() { GLuint id = 0; glCreateBuffers(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
  static GLuint create() { GLuint id = 0; glCreateVertexArrays(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct FramebufferTraits {
  static GLuint create() { GLuint id = 0; glCreateFramebuffers(1, &id); return id; }
  static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct ProgramTraits {
  static GLuint create() { return glCreateProgram(); }
  static void destroy(GLuint id) { glDeleteProgram(id); }
};
struct ShaderTraits {
  static void destroy(GLuint id) { glDeleteShader(id); }
};
struct TextureTraits {
  static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct QueryTraits {
  static GLuint create() { GLuint id = 0; glCreateQueries(GL_TIME_ELAPSED, 1, &id); return id; }
  static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};

using Buffer = Handle<BufferTraits>;
using VertexArray = Handle<VertexArrayTraits>;
using Framebuffer = Handle<FramebufferTraits>;
using Program = Handle<ProgramTraits>;
using Shader = Handle<ShaderTraits>;
using TimerQuery = Handle<QueryTraits>;

// A fence sync (glFenceSync): GLsync is a pointer, not a name, so it has its
// own move-only handle. wait() blocks until the GL commands before it ran.
class Fence {
 public:
  Fence() = default;
  static Fence insert() {
    Fence f;
    f.sync_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    return f;
  }
  ~Fence() { reset(); }
  Fence(const Fence&) = delete;
  Fence& operator=(const Fence&) = delete;
  Fence(Fence&& o) noexcept : sync_(std::exchange(o.sync_, nullptr)) {}
  Fence& operator=(Fence&& o) noexcept {
    if (this != &o) {
      reset();
      sync_ = std::exchange(o.sync_, nullptr);
    }
    return *this;
  }
  void wait() const {
    if (!sync_) return;
    while (glClientWaitSync(sync_, GL_SYNC_FLUSH_COMMANDS_BIT, 1000000000u) == GL_TIMEOUT_EXPIRED) {
    }
  }
  explicit operator bool() const noexcept { return sync_ != nullptr; }
  void reset() noexcept {
    if (sync_) glDeleteSync(sync_);
    sync_ = nullptr;
  }

 private:
  GLsync sync_ = nullptr;
};

// Immutable-storage 2D texture (glTextureStorage2D), the only kind we use.
class Texture2D {
 public:
  Texture2D() = default;
  Texture2D(GLenum internal_format, int width, int height, int levels = 1)
      : width_(width), height_(height) {
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    handle_ = Handle<TextureTraits>(id);
    glTextureStorage2D(id, levels, internal_format, width, height);
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  GLuint id() const noexcept { return handle_.id(); }
  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  explicit operator bool() const noexcept { return bool(handle_); }

 private:
  Handle<TextureTraits> handle_;
  int width_ = 0, height_ = 0;
};

}  // namespace assm::gl
