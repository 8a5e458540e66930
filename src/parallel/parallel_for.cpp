// Executor: a tbb::task_arena of a fixed size; simple_partitioner so chunks follow `grain`.
// No tbb::global_control: it sets a limit for the whole process (the smallest one alive wins),
// so one render on one thread would cap every other TBB user of a host program. An arena asks
// for its threads from TBB's shared pool, which has one worker per core: more threads than
// cores are not granted, and threads() says so.
#include "parallel/parallel_for.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>

namespace candela::parallel {

struct Executor::Arena {
  tbb::task_arena arena;
  explicit Arena(int n) : arena(n) {}
};

Executor::Executor(int threads)
    : threads_(threads > 0 ? std::min(threads, tbb::info::default_concurrency())
                           : tbb::info::default_concurrency()),
      arena_(std::make_unique<Arena>(threads_)) {}

Executor::~Executor() = default;

void Executor::parallel_for(size_t n, size_t grain,
                            const std::function<void(size_t, size_t)>& body) {
  if (n == 0) return;
  if (grain == 0) grain = 1;
  if (threads_ == 1 || n <= grain) {
    for (size_t b = 0; b < n; b += grain) body(b, std::min(n, b + grain));
    return;
  }
  arena_->arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, n, grain),
        [&](const tbb::blocked_range<size_t>& r) { body(r.begin(), r.end()); },
        tbb::simple_partitioner());
  });
}

}  // namespace candela::parallel
