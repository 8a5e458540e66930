// Parallel loops over index ranges, on a fixed number of threads (oneTBB underneath).
// Work is split into chunks; which thread runs a chunk is unspecified, so callers write results
// to per-index slots and never depend on order: that keeps every picture bit-identical for any
// thread count. Each Executor is its own tbb::task_arena: nothing it does limits or changes
// other users of TBB in the same process.
#pragma once
#include <cstddef>
#include <functional>
#include <memory>

namespace candela::parallel {

class Executor {
 public:
  // threads <= 0: one per core; more than the cores (TBB's pool) are not granted.
  explicit Executor(int threads = 0);
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  int threads() const { return threads_; }
  // Calls body(begin, end) for disjoint chunks covering [0, n), each at most `grain` long.
  void parallel_for(size_t n, size_t grain, const std::function<void(size_t, size_t)>& body);

 private:
  struct Arena;
  int threads_;
  std::unique_ptr<Arena> arena_;
};

}  // namespace candela::parallel
