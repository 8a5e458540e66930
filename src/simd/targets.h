// The SIMD layer: Google Highway (hwy/highway.h) with runtime dispatch. A kernel is written once,
// width-generic, in a file that includes hwy/foreach_target.h (compiled for every x86-64 target
// Highway knows: SSE2/SSSE3/SSE4, AVX2, AVX-512; NEON/SVE on ARM) and is called through
// HWY_DYNAMIC_DISPATCH, which picks the best target the CPU supports on first use. One binary
// therefore runs at its best on any x86-64, without -march flags. Every kernel keeps a scalar
// twin; tests force each target with ScopedTarget and compare.
// This header: which targets were compiled in and which one runs, by name, and forcing one.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace candela::simd {

struct Target {
  int64_t bits = 0;  // Highway's HWY_* target bit
  std::string name;  // "AVX3", "AVX2", "SSE4", "EMU128", ...
};

// The targets compiled into this binary that this CPU can run, best first.
std::vector<Target> available_targets();

// The target dynamic dispatch uses now (the best available one, unless a ScopedTarget is alive).
Target current_target();

// For tests and benchmarks only: restricts dispatch to `target` while alive, then restores the
// CPU's own choice. Highway's dispatch state is per process, so only one may be alive at a time
// and no render may run on another thread meanwhile.
class ScopedTarget {
 public:
  explicit ScopedTarget(const Target& target);
  ~ScopedTarget();
  ScopedTarget(const ScopedTarget&) = delete;
  ScopedTarget& operator=(const ScopedTarget&) = delete;
};

}  // namespace candela::simd
