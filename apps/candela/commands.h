// The subcommands of the candela CLI. Exit status: 0 success, 1 bad input, 2 usage.
#pragma once
#include <string>
#include <vector>

namespace candela::app {

struct BenchOptions {
  std::vector<std::string> only;  // empty: all of mesh, fill, setup
  std::vector<int> threads{1, 2};
  int frames = 9;
  int warmup = 2;
  std::string data_dir;
  std::string examples_dir;       // the Cornell boxes of the gi benchmarks
  int gi_reference_spp = 1024;
};

int run_bench(const BenchOptions& options);

}  // namespace candela::app
