// WorkQueue (see work_queue.h). Messages: a worker sends kAsk (empty) and receives kItem (one
// int64: the item, or -1 for "no more"); a result is kResult (int64 item, then the bytes). MPI
// keeps messages between two ranks in order, so a worker's result reaches the server before its
// next request, and "no more" to every worker means every result is in. The server polls with
// short sleeps rather than blocking in MPI_Recv, which in OpenMPI spins a core that the
// rendering threads need.
#include "work_queue.h"

#include <chrono>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace candela::distributed {
namespace {

constexpr int kAsk = 101, kItem = 102, kResult = 103;

}  // namespace

WorkQueue::WorkQueue(MPI_Comm comm, size_t count, Deliver deliver)
    : comm_(comm), count_(count), deliver_(std::move(deliver)) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  MPI_Barrier(comm_);  // every rank is ready before any asks
  if (rank_ == 0 && size_ > 1) server_ = std::thread([this] { serve(); });
}

WorkQueue::~WorkQueue() {
  if (server_.joinable()) server_.join();
}

std::optional<size_t> WorkQueue::next() {
  if (rank_ == 0) {
    const size_t item = counter_.fetch_add(1);
    if (item >= count_) return std::nullopt;
    return item;
  }
  MPI_Send(nullptr, 0, MPI_BYTE, 0, kAsk, comm_);
  int64_t item = -1;
  MPI_Recv(&item, 1, MPI_INT64_T, 0, kItem, comm_, MPI_STATUS_IGNORE);
  if (item < 0) return std::nullopt;
  return size_t(item);
}

void WorkQueue::send_result(size_t item, const std::vector<char>& bytes) {
  if (rank_ == 0) {
    const std::lock_guard lock(deliver_mutex_);
    if (deliver_) deliver_(item, bytes);
    return;
  }
  std::vector<char> message(sizeof(int64_t) + bytes.size());
  const int64_t index = int64_t(item);
  std::memcpy(message.data(), &index, sizeof index);
  std::memcpy(message.data() + sizeof index, bytes.data(), bytes.size());
  if (message.size() > size_t(INT32_MAX)) throw std::length_error("a result over 2 GiB");
  MPI_Send(message.data(), int(message.size()), MPI_BYTE, 0, kResult, comm_);
}

void WorkQueue::serve() {
  int working = size_ - 1;
  std::vector<char> message, bytes;
  while (working > 0) {
    int ready = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, comm_, &ready, &status);
    if (!ready) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    if (status.MPI_TAG == kAsk) {
      MPI_Recv(nullptr, 0, MPI_BYTE, status.MPI_SOURCE, kAsk, comm_, MPI_STATUS_IGNORE);
      const size_t item = counter_.fetch_add(1);
      const int64_t reply = item < count_ ? int64_t(item) : -1;
      if (reply < 0) --working;
      MPI_Send(&reply, 1, MPI_INT64_T, status.MPI_SOURCE, kItem, comm_);
    } else if (status.MPI_TAG == kResult) {
      int n = 0;
      MPI_Get_count(&status, MPI_BYTE, &n);
      message.resize(size_t(n));
      MPI_Recv(message.data(), n, MPI_BYTE, status.MPI_SOURCE, kResult, comm_, MPI_STATUS_IGNORE);
      int64_t item = 0;
      std::memcpy(&item, message.data(), sizeof item);
      bytes.assign(message.begin() + sizeof item, message.end());
      const std::lock_guard lock(deliver_mutex_);
      if (deliver_) deliver_(size_t(item), bytes);
    } else {
      MPI_Recv(nullptr, 0, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, comm_, MPI_STATUS_IGNORE);
    }
  }
}

void WorkQueue::finish() {
  if (server_.joinable()) server_.join();
  MPI_Barrier(comm_);
}

}  // namespace candela::distributed
