#pragma once
// The CPU backend's scheduler: per-pixel work over screen tiles on a oneTBB
// work-stealing arena (as Cycles' CPU device runs its kernels). Per-pixel
// cost varies by orders of magnitude between lit pixels and wide penumbrae,
// so tiles are small and stolen, not split evenly. Every pixel's result
// depends on that pixel alone, so the thread count never changes an image.
#include "core/frame_control.h"

#include <functional>
#include <memory>

namespace assm::cpu {

// Tiles are wide and short: each row of a tile then reads the G-buffer and
// writes the per-pixel buffers along whole cache lines that the hardware
// prefetcher streams. 8x8 tiles (two lines of a vec4 buffer per row) made
// the ADAPTIVE visibility stage 8% slower (docs/performance.md).
inline constexpr int kTileWidth = 128, kTileHeight = 4;  // pixels

class TileRunner {
 public:
  explicit TileRunner(int threads = 0);  // 0: every core
  ~TileRunner();
  TileRunner(const TileRunner&) = delete;
  TileRunner& operator=(const TileRunner&) = delete;
  int threads() const { return threads_; }
  static int all_cores();  // the threads of TileRunner(0)

  // f(x0, y0, x1, y1) on each tile [x0, x1) x [y0, y1) of a width x height
  // image. Checks `token` between tiles and throws Cancelled once it is
  // cancelled (remaining tiles are dropped); reports tiles done to it.
  void for_each_tile(int width, int height, const std::function<void(int, int, int, int)>& f,
                     const FrameToken& token) const;
  // f(begin, end) over [0, n) in chunks, for work that is not per pixel.
  void for_each(int n, const std::function<void(int, int)>& f, const FrameToken& token) const;

 private:
  struct Arena;  // a tbb::task_arena of threads_ threads
  int threads_ = 1;
  std::unique_ptr<Arena> arena_;
};

}  // namespace assm::cpu
