#include "gl/render_thread.h"

namespace assm::gl {

RenderThread::RenderThread(const ContextOptions& options) {
  std::promise<void> started;
  std::future<void> ready = started.get_future();
  thread_ = std::thread(&RenderThread::loop, this, options, std::move(started));
  try {
    ready.get();
  } catch (...) {
    thread_.join();
    throw;
  }
}

RenderThread::~RenderThread() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void RenderThread::post(std::function<void()> work) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(work));
  }
  wake_.notify_one();
}

void RenderThread::loop(ContextOptions options, std::promise<void> started) {
  try {
    context_ = std::make_unique<EglContext>(options, &log_);
  } catch (...) {
    started.set_exception(std::current_exception());
    return;
  }
  started.set_value();
  for (;;) {
    std::function<void()> work;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) break;  // stop requested and nothing left to do
      work = std::move(queue_.front());
      queue_.pop_front();
    }
    work();  // packaged_task stores exceptions for the caller
  }
  context_.reset();
}

}  // namespace assm::gl
