// The llvmpipe peer seen from candela-bench: a candela-llvmpipe child process (built when Mesa's
// OSMesa is found; llvmpipe/llvmpipe_runner.cpp) rendering the same workload, driven one frame
// at a time over pipes so that the two renderers' frames alternate and share the machine's load.
#pragma once
#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"

namespace candela::bench {

// candela-llvmpipe beside this program, or "" when it was not built.
std::string find_llvmpipe_runner();

class LlvmpipePeer {
 public:
  // Starts `runner` with `args` and LP_NUM_THREADS=threads, and waits until it has built the
  // workload and its GL context.
  static Result<LlvmpipePeer> start(const std::string& runner, const std::vector<std::string>& args,
                                    int threads);
  LlvmpipePeer(LlvmpipePeer&& o) noexcept;
  LlvmpipePeer& operator=(LlvmpipePeer&&) = delete;
  ~LlvmpipePeer();

  const std::string& renderer() const { return renderer_; }  // GL_RENDERER, e.g. "llvmpipe (...)"
  // Milliseconds of frames first .. first + count - 1.
  Result<std::vector<double>> frames(int first, int count);
  struct Counts {
    uint64_t samples_passed = 0, primitives_generated = 0;
  };
  Result<Counts> check(int frame);

 private:
  LlvmpipePeer() = default;
  Result<std::string> request(const std::string& line);
  pid_t pid_ = -1;
  int to_child_ = -1, from_child_ = -1;
  std::string renderer_, pending_;
};

}  // namespace candela::bench
