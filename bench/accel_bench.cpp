// `candela bench --only trace-accel` (opt-in): the three acceleration structures side by side on
// the meshes of the trace bench: build time and primary (one ray at a time) and incoherent AO
// (any hit) Mrays/s of the 8-wide BVH, the uniform grid and the SAH kd-tree (ray_bench.h's rays),
// each figure a median, the structures' runs alternated within each repetition so that a change
// in the machine's load falls on all three; the kd-tree's size, depth and references beside.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "bench.h"
#include "core/timer.h"
#include "io/obj.h"
#include "ray_bench.h"

namespace candela::bench {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

constexpr const char* kMeshes[] = {"stanford-bunny", "spot", "teapot", "cow", "fandisk"};
constexpr trace::AccelKind kKinds[3] = {trace::AccelKind::Bvh, trace::AccelKind::Grid,
                                        trace::AccelKind::Kd};

bool load_one_mesh(const std::string& path, scene::Mesh& out) {
  scene::Scene sc;
  sc.materials.push_back({});
  if (auto r = io::add_obj(sc, path, scene::kNone, nullptr); !r || sc.meshes.empty()) return false;
  for (const scene::Mesh& m : sc.meshes) {
    const uint32_t base = static_cast<uint32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), m.positions.begin(), m.positions.end());
    for (uint32_t i : m.indices) out.indices.push_back(base + i);
  }
  return true;
}

}  // namespace

int run_accel_bench(const TraceBenchOptions& o) {
  std::printf(
      "trace-accel bench: %d warm-up + %d measured runs, median reported; build ms, Mrays/s of "
      "primary rays one at a time and incoherent AO (%d a hit, any hit)\n",
      o.warmup, o.frames, kIncoherentPerHit);
  std::printf("%-15s %7s %3s | %8s %8s %8s | %7s %7s %7s | %7s %7s %7s | %7s %5s %6s %s\n", "mesh",
              "tris", "thr", "bvh", "grid", "kd", "bvh", "grid", "kd", "bvh", "grid", "kd",
              "kd nodes", "depth", "refs/t", "hits equal");
  int rc = 0;
  for (const char* name : kMeshes) {
    const std::string path = o.data_dir + "/meshes/" + name + ".obj";
    if (!std::filesystem::exists(path)) continue;
    scene::Mesh mesh;
    if (!load_one_mesh(path, mesh)) {
      std::fprintf(stderr, "bench: cannot load %s\n", path.c_str());
      rc = 1;
      continue;
    }
    for (int t : o.threads) {
      parallel::Executor ex(t);
      std::vector<double> build[3], primary[3], ao[3];
      std::vector<trace::MeshAccel> m(3);
      for (int i = 0; i < o.warmup + o.frames; ++i)
        for (int k = 0; k < 3; ++k) {
          Stopwatch sw;
          m[k] = trace::build_mesh_accel(mesh, kKinds[k], ex);
          if (i >= o.warmup) build[k].push_back(sw.milliseconds());
        }
      PrimaryHits hits;
      uint64_t primary_hits[3];
      for (int k = 0; k < 3; ++k)
        primary_hits[k] = bench_primary(m[k], ex, k == 0 ? &hits : nullptr).hits;
      for (int i = 0; i < o.warmup + o.frames; ++i)
        for (int k = 0; k < 3; ++k) {
          const RayBenchResult p = bench_primary(m[k], ex, nullptr);
          const RayBenchResult a = bench_incoherent(m[k], hits, ex);
          if (i >= o.warmup)
            primary[k].push_back(p.mrays_per_s()), ao[k].push_back(a.mrays_per_s());
        }
      const trace::KdBuildStats& ks = m[2].kd.stats;
      const bool equal = primary_hits[0] == primary_hits[1] && primary_hits[0] == primary_hits[2];
      std::printf(
          "%-15s %7zu %3d | %8.2f %8.2f %8.2f | %7.2f %7.2f %7.2f | %7.2f %7.2f %7.2f | %8zu %5zu "
          "%6.2f %s\n",
          name, mesh.triangle_count(), t, median(build[0]), median(build[1]), median(build[2]),
          median(primary[0]), median(primary[1]), median(primary[2]), median(ao[0]), median(ao[1]),
          median(ao[2]), ks.nodes, ks.max_depth,
          m[2].size() ? double(ks.references) / double(m[2].size()) : 0.0, equal ? "yes" : "NO");
      std::fflush(stdout);
      if (!equal) rc = 1;
    }
  }
  return rc;
}

}  // namespace candela::bench
