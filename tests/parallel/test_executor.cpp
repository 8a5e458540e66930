// The executor changes nothing process-wide: while a one-thread Executor lives and works, oneTBB's
// global parallelism limit is what it was without it, and TBB work outside it still gets every
// core (a task arena per executor, no tbb::global_control).
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <vector>

#include "parallel/parallel_for.h"

namespace candela::parallel {
namespace {

size_t global_limit() {
  return tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
}

TEST(Executor, ChangesNoProcessWideLimit) {
  const size_t before = global_limit();
  Executor one(1);
  std::atomic<size_t> sum{0};
  one.parallel_for(100, 1, [&](size_t b, size_t e) { sum += e - b; });
  EXPECT_EQ(sum.load(), 100u);
  EXPECT_EQ(global_limit(), before);
  EXPECT_EQ(tbb::this_task_arena::max_concurrency(), tbb::info::default_concurrency());
  Executor all(0);
  EXPECT_EQ(all.threads(), tbb::info::default_concurrency());
  EXPECT_EQ(global_limit(), before);
}

TEST(Executor, CoversTheRangeInGrainSizedChunks) {
  for (int threads : {1, 2, 7}) {
    Executor ex(threads);
    EXPECT_LE(ex.threads(), tbb::info::default_concurrency());
    std::vector<int> seen(1000, 0);
    ex.parallel_for(seen.size(), 16, [&](size_t b, size_t e) {
      EXPECT_LE(e - b, 16u);
      for (size_t i = b; i < e; ++i) ++seen[i];
    });
    for (int v : seen) ASSERT_EQ(v, 1);
  }
}

}  // namespace
}  // namespace candela::parallel
