#pragma once
// Cancelling a frame and following its progress from another thread. The
// caller (Python, Blender's test_break) cancels; the render checks between
// stages and between screen tiles (cpu/tiles.h) and stops with Cancelled.
#include <atomic>
#include <cstdint>
#include <stdexcept>

namespace assm {

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("the render was cancelled") {}
};

class FrameControl {
 public:
  // Cancels every frame started or queued before this call; later frames run.
  void cancel() { epoch_.fetch_add(1, std::memory_order_acq_rel); }
  uint64_t epoch() const { return epoch_.load(std::memory_order_acquire); }
  // Fraction of the frame in flight done, in [0, 1].
  double progress() const { return progress_.load(std::memory_order_relaxed); }
  void set_progress(double p) { progress_.store(p, std::memory_order_relaxed); }

 private:
  std::atomic<uint64_t> epoch_{0};
  std::atomic<double> progress_{0.0};
};

// What one frame sees of its FrameControl: cancelled once cancel() was
// called after the frame was queued. A default token is never cancelled.
class FrameToken {
 public:
  FrameToken() = default;
  explicit FrameToken(FrameControl* c) : control_(c), epoch_(c ? c->epoch() : 0) {}
  bool cancelled() const { return control_ && control_->epoch() != epoch_; }
  void check() const {
    if (cancelled()) throw Cancelled();
  }
  // Progress within the current step [begin, end) of the frame.
  void set_step(double begin, double end) {
    step_begin_ = begin;
    step_end_ = end;
    report(0.0);
  }
  void report(double fraction_of_step) const {
    if (control_) control_->set_progress(step_begin_ + (step_end_ - step_begin_) * fraction_of_step);
  }

 private:
  FrameControl* control_ = nullptr;
  uint64_t epoch_ = 0;
  double step_begin_ = 0.0, step_end_ = 1.0;
};

}  // namespace assm
