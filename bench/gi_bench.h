// The global-illumination benchmarks (bench_gi.cpp): path-tracer rate, time to an RMS error
// against a reference, photon shooting and gathering.
#pragma once
#include <string>
#include <vector>

namespace candela::bench {

struct GiBenchOptions {
  std::vector<int> threads{1, 2};
  int frames = 3, warmup = 1;
  std::string examples_dir;
  int reference_spp = 1024;
  bool path = true, rms = true, photon = true;
};

int run_gi_bench(const GiBenchOptions& options);

}  // namespace candela::bench
