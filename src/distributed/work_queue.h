// Dynamic hand-out of work items 0 .. count-1 across the ranks of a communicator, as a
// rendering farm's master does: every rank asks for its next item when it is free, so a slow
// item delays only the rank that has it. Rank 0 serves the requests from a thread of its own
// (MPI_THREAD_SERIALIZED: while it runs, rank 0's caller makes no MPI call) and takes items
// itself from the same counter. A rank may send a result (bytes) for its item to rank 0, where
// deliver(item, bytes) runs, one call at a time; results of rank 0's own items are delivered
// directly. Every rank must call next() until it returns nullopt, then finish().
#pragma once
#include <mpi.h>

#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace candela::distributed {

class WorkQueue {
 public:
  using Deliver = std::function<void(size_t item, const std::vector<char>& bytes)>;
  // Collective over comm; deliver is called on rank 0 only.
  WorkQueue(MPI_Comm comm, size_t count, Deliver deliver = nullptr);
  ~WorkQueue();
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;

  std::optional<size_t> next();
  void send_result(size_t item, const std::vector<char>& bytes);
  // Rank 0: waits until every other rank has been told there is no more work, and every result
  // sent before has been delivered.
  void finish();

 private:
  void serve();

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  size_t count_;
  Deliver deliver_;
  std::atomic<size_t> counter_{0};  // rank 0: the next item to hand out
  std::mutex deliver_mutex_;
  std::thread server_;
};

}  // namespace candela::distributed
