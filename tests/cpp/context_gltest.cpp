// EGL context on its render thread (needs EGL).
#include "gl/render_thread.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <thread>

namespace {

TEST(ContextGLTest, CreatesAnOpenGL45CoreContextOnItsOwnThread) {
  assm::gl::RenderThread t({.platform = assm::gl::Platform::Auto, .debug = true});
  EXPECT_NE(t.context().version().find("4.5"), std::string::npos) << t.context().version();
  EXPECT_TRUE(t.context().debug());
  const auto caller = std::this_thread::get_id();
  const auto worker = t.run([] { return std::this_thread::get_id(); });
  EXPECT_NE(caller, worker);
  // The caller's thread never has the context current.
  EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
  const GLint profile = t.run([] {
    GLint mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    return mask;
  });
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_TRUE(t.debug_log().take().empty());
}

TEST(ContextGLTest, DebugOutputReportsErrors) {
  assm::gl::RenderThread t({.platform = assm::gl::Platform::Auto, .debug = true});
  t.run([] { glEnable(0x1234); });
  EXPECT_FALSE(t.debug_log().take().empty());
}

TEST(ContextGLTest, ExceptionsComeBackToTheCaller) {
  assm::gl::RenderThread t({});
  EXPECT_THROW(t.run([]() -> int { throw std::runtime_error("boom"); }), std::runtime_error);
  EXPECT_EQ(t.run([] { return 42; }), 42);  // the thread survives
}

}  // namespace

namespace {

// EGL displays are shared in a process: closing one context must not take
// the others down (a viewport and an F12 render live side by side).
TEST(ContextGLTest, ClosingOneContextLeavesOthersWorking) {
  assm::gl::RenderThread a({});
  { assm::gl::RenderThread b({}); }
  const GLenum error = a.run([] {
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    glDeleteBuffers(1, &buffer);
    return glGetError();
  });
  EXPECT_EQ(error, GLenum(GL_NO_ERROR));
  EXPECT_NE(a.run([] { return eglGetCurrentContext(); }), EGL_NO_CONTEXT);
}

}  // namespace
