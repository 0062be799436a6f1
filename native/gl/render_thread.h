#pragma once
// One dedicated native thread that owns the EGL context: every GL call runs
// there. Callers hand it work with run() and wait for the result; the
// context is never made current on the caller's thread (Blender's thread has
// its own GL context, and libglvnd cannot mix them on one thread).
#include "gl/egl_context.h"

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

namespace assm::gl {

class RenderThread {
 public:
  // Starts the thread and creates the context there; rethrows its failure.
  explicit RenderThread(const ContextOptions& options);
  ~RenderThread();  // finishes queued work, destroys the context, joins
  RenderThread(const RenderThread&) = delete;
  RenderThread& operator=(const RenderThread&) = delete;

  // Runs f on the render thread and returns its result (or rethrows).
  template <class F>
  auto run(F&& f) -> decltype(f()) {
    using R = decltype(f());
    std::packaged_task<R()> task(std::forward<F>(f));
    std::future<R> result = task.get_future();
    post([&task] { task(); });
    return result.get();
  }

  // Queues f on the render thread and returns at once; the future holds its
  // result (or exception). f must own what it uses.
  template <class F>
  auto submit(F&& f) -> std::future<decltype(f())> {
    using R = decltype(f());
    auto task = std::make_shared<std::packaged_task<R()>>(std::forward<F>(f));
    std::future<R> result = task->get_future();
    post([task] { (*task)(); });
    return result;
  }

  const EglContext& context() const { return *context_; }
  DebugLog& debug_log() { return log_; }

 private:
  void post(std::function<void()> work);
  void loop(ContextOptions options, std::promise<void> started);

  DebugLog log_;
  std::unique_ptr<EglContext> context_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> queue_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace assm::gl
