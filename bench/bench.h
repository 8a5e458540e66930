// candela-bench (what `candela bench` runs): the whole-frame benchmarks of every renderer. Exit
// status: 0 success, 1 missing data or a failed check, 2 usage.
#pragma once
#include <string>
#include <vector>

namespace candela::bench {

struct BenchOptions {
  std::vector<std::string> only;  // empty: all of mesh, fill, setup
  std::vector<int> threads{1, 2};
  int frames = 9;
  int warmup = 2;
  std::string data_dir;
  std::string examples_dir;  // the Cornell boxes of the gi benchmarks
  int gi_reference_spp = 1024;
  // The rasterizer workloads' image size, and the mesh's subdivision (each triangle into n^2).
  int width = 1920, height = 1080, subdivide = 1;
  bool vs_llvmpipe = false;     // every rasterizer figure beside llvmpipe's, frames alternated
  std::string llvmpipe_runner;  // candela-llvmpipe; "" when not built
};

int run_bench(const BenchOptions& options);

struct TraceBenchOptions {
  std::vector<int> threads{1, 2};
  int frames = 3;  // measured runs per figure (median reported)
  int warmup = 1;
  std::string data_dir;       // holds meshes/stanford-bunny.obj
  std::string whitted_scene;  // examples/whitted.json
};

// BVH build of the bunny, primary and incoherent Mrays/s (ray_bench.h), and the Whitted example
// at 1920x1080 with 1 and 4 samples per pixel, at each thread count. Prints a table; returns 0,
// or 1 when the data is missing.
int run_trace_bench(const TraceBenchOptions& options);

// `candela bench --only radiosity` (radiosity_bench.cpp): the default radiosity solve of
// examples/cornell_diffuse.json at each thread count. Returns 0, or 1 when the scene is missing.
int run_radiosity_bench(const std::string& examples_dir, const std::vector<int>& threads);

// `candela bench --only trace-verify` (opt-in, about a minute): BVH, grid, kd-tree and brute force
// on 100,000 seeded random rays on the bunny (ray_bench.h, verify_accels). Returns 0 when all
// agree.
int run_trace_verify(const std::string& data_dir, int threads);

// `candela bench --only trace-accel` (opt-in; accel_bench.cpp): BVH, grid and kd-tree side by
// side on the trace bench's meshes: build ms, primary and incoherent AO Mrays/s. Returns 1 when
// a mesh fails to load or the structures' primary hit counts differ.
int run_accel_bench(const TraceBenchOptions& options);

// `candela bench --only trace-scaling` (opt-in, minutes): spot subdivided 0 to 4 times (5,856 to
// 1.5M triangles): build time, bytes per triangle and the ray rates beside Embree, at the last
// thread count.
int run_trace_scaling(const TraceBenchOptions& options);

// `candela bench --only api-views,api-memory` (opt-in; api_bench.cpp): the public API's
// per-frame cost on 100 views of the bunny with every AOV, and a 1080p frame's peak memory.
int run_api_bench(const BenchOptions& options, bool views, bool memory);

// `candela bench --only npr` (opt-in; npr_bench.cpp): frame time of the mesh workload plain and
// with each non-photorealistic pass (toon, lines, image edges, hatching, all).
int run_npr_bench(const BenchOptions& options);

}  // namespace candela::bench
