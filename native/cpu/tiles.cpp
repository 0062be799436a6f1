#include "cpu/tiles.h"

#include <tbb/blocked_range.h>
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <atomic>

namespace assm::cpu {

struct TileRunner::Arena {
  explicit Arena(int threads) : arena(threads) {}
  tbb::task_arena arena;
  template <class F>
  void execute(F&& f) {
    arena.execute(std::forward<F>(f));
  }
};

int TileRunner::all_cores() { return tbb::this_task_arena::max_concurrency(); }

TileRunner::TileRunner(int threads) {
  threads_ = threads > 0 ? threads : all_cores();
  arena_ = std::make_unique<Arena>(threads_);
}

TileRunner::~TileRunner() = default;

void TileRunner::for_each_tile(int width, int height, const std::function<void(int, int, int, int)>& f,
                               const FrameToken& token) const {
  token.check();
  const int tx = (width + kTileWidth - 1) / kTileWidth, ty = (height + kTileHeight - 1) / kTileHeight;
  const double total = double(tx) * double(ty);
  std::atomic<int> done{0};
  tbb::task_group_context context;
  arena_->execute([&] {
    tbb::parallel_for(
        tbb::blocked_range2d<int>(0, ty, 1, 0, tx, 1),
        [&](const tbb::blocked_range2d<int>& r) {
          for (int j = r.rows().begin(); j != r.rows().end(); ++j)
            for (int i = r.cols().begin(); i != r.cols().end(); ++i) {
              if (token.cancelled()) {
                context.cancel_group_execution();
                return;
              }
              const int x0 = i * kTileWidth, y0 = j * kTileHeight;
              f(x0, y0, std::min(x0 + kTileWidth, width), std::min(y0 + kTileHeight, height));
              const int d = done.fetch_add(1, std::memory_order_relaxed) + 1;
              if ((d & 63) == 0) token.report(d / total);
            }
        },
        tbb::simple_partitioner(), context);
  });
  token.check();
  token.report(1.0);
}

void TileRunner::for_each(int n, const std::function<void(int, int)>& f, const FrameToken& token) const {
  token.check();
  tbb::task_group_context context;
  arena_->execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, n),
        [&](const tbb::blocked_range<int>& r) {
          if (token.cancelled()) {
            context.cancel_group_execution();
            return;
          }
          f(r.begin(), r.end());
        },
        tbb::auto_partitioner(), context);
  });
  token.check();
}

}  // namespace assm::cpu
