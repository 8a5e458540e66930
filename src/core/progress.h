// Progress of a long computation and its cancellation, reported to whoever asked (the public
// API's callback, which the CLI prints): library code never writes to stderr itself.
// In: fractions in [0, 1] of a named stage, from any thread. Out: calls of the callback, one at a
// time (a mutex), at most about every kMinInterval seconds or when the stage changes or ends;
// the callback's false answer cancels, and every later report and cancelled() say so.
// A null Progress* in a settings struct means nobody listens.
#pragma once
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <string>

namespace candela {

class Progress {
 public:
  // false: cancel the computation.
  using Callback = std::function<bool(double fraction, const std::string& stage)>;
  // Reports closer together than this are dropped (except the first and last of a stage): a
  // callback into Python or a terminal costs microseconds, a tile of pixels less.
  static constexpr double kMinInterval = 0.05;

  explicit Progress(Callback callback) : callback_(std::move(callback)) {}

  // Thread-safe. Returns false once cancelled.
  bool report(double fraction, const char* stage);
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  Callback callback_;
  std::mutex mutex_;
  std::string stage_;
  std::chrono::steady_clock::time_point last_{};
  std::atomic<bool> cancelled_{false};
};

// For the settings structs: report when someone listens; false when cancelled.
inline bool report(Progress* p, double fraction, const char* stage) {
  return p == nullptr || p->report(fraction, stage);
}
inline bool cancelled(const Progress* p) {
  return p != nullptr && p->cancelled();
}

}  // namespace candela
