// Progress reports, serialised and thinned out (see progress.h).
#include "core/progress.h"

namespace candela {

bool Progress::report(double fraction, const char* stage) {
  if (cancelled()) return false;
  const auto now = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_, std::try_to_lock);
  // Another thread is reporting: this report adds nothing a moment later, unless it ends a stage.
  if (!lock.owns_lock()) {
    if (fraction < 1) return !cancelled();
    lock.lock();
  }
  if (cancelled()) return false;  // decided while this thread waited
  const bool new_stage = stage_ != stage;
  if (!new_stage && fraction < 1 &&
      std::chrono::duration<double>(now - last_).count() < kMinInterval)
    return !cancelled();
  stage_ = stage;
  last_ = now;
  if (callback_ && !callback_(fraction, stage_)) cancelled_.store(true, std::memory_order_relaxed);
  return !cancelled();
}

}  // namespace candela
