#pragma once
// Per-stage times, two ways. gpu_ms: GL_TIME_ELAPSED timer queries, the GPU's
// own measure on hardware drivers. stage_ms: wall time of each stage closed by
// glFinish, which is what a stage costs on Mesa llvmpipe, whose timer queries
// do not measure compute dispatches (seen: 1e-6 ms for a full-screen compute
// pass, and a first query spanning the process lifetime). The glFinish
// serialises the GPU, so wall times are taken only when asked for
// (set_wall_times). Stages of the same name (one per light) add up. Queries
// do not nest: begin/end pairs only.
#include "gl/handles.h"

#include <chrono>
#include <utility>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace assm::render {

class StageTimers {
 public:
  void begin(const std::string& stage) {
    if (queries_) {
      if (used_ == pool_.size()) pool_.push_back(gl::TimerQuery::create());
      glBeginQuery(GL_TIME_ELAPSED, pool_[used_].id());
    }
    names_.push_back(stage);
    start_ = std::chrono::steady_clock::now();
  }
  void end() {
    if (queries_) glEndQuery(GL_TIME_ELAPSED);
    if (wall_) {
      glFinish();
      stage_ms_[names_.back()] +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    }
    ++used_;
  }
  // Whether end() waits for GL (glFinish) and records the stage's wall time.
  void set_wall_times(bool on) { wall_ = on; }
  // Whether timer queries are issued (not where the driver's mean nothing:
  // DriverWorkarounds::no_timer_queries); without them collect() is empty.
  void set_queries(bool on) { queries_ = on; }
  // Wall milliseconds per stage since the last call, and resets.
  std::map<std::string, double> take_stage_ms() { return std::exchange(stage_ms_, {}); }
  // Waits for the results, returns milliseconds per stage and resets.
  std::map<std::string, double> collect() {
    std::map<std::string, double> ms;
    for (size_t i = 0; queries_ && i < used_; ++i) {
      GLuint64 ns = 0;
      glGetQueryObjectui64v(pool_[i].id(), GL_QUERY_RESULT, &ns);
      ms[names_[i]] += double(ns) * 1e-6;
    }
    used_ = 0;
    names_.clear();
    return ms;
  }

 private:
  std::vector<gl::TimerQuery> pool_;
  std::vector<std::string> names_;
  size_t used_ = 0;
  bool wall_ = false;
  bool queries_ = true;
  std::map<std::string, double> stage_ms_;
  std::chrono::steady_clock::time_point start_;
};

// RAII scope for one timed stage.
class TimedStage {
 public:
  TimedStage(StageTimers& t, const std::string& stage) : t_(t) { t_.begin(stage); }
  ~TimedStage() { t_.end(); }
  TimedStage(const TimedStage&) = delete;
  TimedStage& operator=(const TimedStage&) = delete;

 private:
  StageTimers& t_;
};

}  // namespace assm::render
