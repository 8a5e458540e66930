// candela-bench: the whole-frame benchmarks of every renderer (what `candela bench` runs).
//   candela-bench [--only mesh,fill,setup,helmet,trace,radiosity] [--threads 1,2] [--data DIR]
//                 [--vs-llvmpipe] [--width W --height H] [--subdivide N]
// The shared test data and the example scenes are found without paths compiled in
// (bench_paths.h): --data / --examples, then $CANDELA_DATA / $CANDELA_EXAMPLES, then the
// folders beside this program, its parents and the working directory.
#include <CLI/CLI.hpp>

#include "bench.h"
#include "bench_paths.h"
#include "llvmpipe_peer.h"

int main(int argc, char** argv) {
  using namespace candela::bench;
  CLI::App cli{
      "candela bench: rasterizer (mesh, fill, setup), ray tracer (trace), radiosity; gi and "
      "trace-verify opt-in"};
  BenchOptions bo;
  cli.add_option("--only", bo.only,
                 "benchmarks to run: mesh, fill, setup, trace, radiosity; opt-in: helmet, npr, "
                 "trace-verify, trace-accel, trace-scaling, gi (or gi-path, gi-rms, gi-photon)")
      ->delimiter(',');
  cli.add_option("--threads", bo.threads, "thread counts")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  cli.add_option("--frames", bo.frames, "measured frames (median reported)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--warmup", bo.warmup, "frames before measuring")->check(CLI::NonNegativeNumber);
  cli.add_option("--data", bo.data_dir,
                 "folder of the shared test data (meshes/); default: $CANDELA_DATA or "
                 "../shared/data found near this program");
  cli.add_option("--examples", bo.examples_dir,
                 "folder of the example scenes; default: $CANDELA_EXAMPLES or examples/ found near "
                 "this program");
  cli.add_option("--width", bo.width, "rasterizer workloads: image width")
      ->check(CLI::Range(1, 16384));
  cli.add_option("--height", bo.height, "rasterizer workloads: image height")
      ->check(CLI::Range(1, 16384));
  cli.add_option("--subdivide", bo.subdivide,
                 "mesh: split every bunny triangle into N^2 (N = 5: 1.7M triangles)")
      ->check(CLI::Range(1, 16));
  cli.add_flag("--vs-llvmpipe", bo.vs_llvmpipe,
               "measure mesh, fill and setup beside Mesa's llvmpipe (candela-llvmpipe), frames "
               "alternated; LP_NUM_THREADS follows --threads");
  cli.add_option("--gi-reference-spp", bo.gi_reference_spp,
                 "gi-rms: samples per pixel of the reference")
      ->check(CLI::Range(16, 1 << 20));
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (bo.data_dir.empty())
    bo.data_dir = find_folder("CANDELA_DATA", {"../shared/data", "shared/data"}, argv[0]);
  if (bo.examples_dir.empty())
    bo.examples_dir =
        find_folder("CANDELA_EXAMPLES", {"examples", "share/candela/examples"}, argv[0]);
  bo.llvmpipe_runner = find_llvmpipe_runner();
  return run_bench(bo);
}
