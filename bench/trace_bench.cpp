// `candela bench --only trace` and `--only trace-verify`: on the bunny and the other meshes of the
// shared data, BVH build and primary, coherent and incoherent ray rates (ray_bench.h), each
// beside Embree (embree_peer.h) when it is present, runs alternated between the two tracers so
// that a change in the machine's load falls on both; then the Whitted example at 1920x1080.
// Medians after warm-up.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <unordered_map>
#include <vector>

#include "bench.h"
#include "core/timer.h"
#include "embree_peer.h"
#include "io/obj.h"
#include "io/scene_file.h"
#include "ray_bench.h"
#include "trace/render.h"

namespace candela::bench {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

template <class F>
double median_ms(const TraceBenchOptions& o, F&& run) {
  std::vector<double> ms;
  for (int i = 0; i < o.warmup + o.frames; ++i) {
    const double t = run();
    if (i >= o.warmup) ms.push_back(t);
  }
  return median(ms);
}

// The meshes of the benchmark, the bunny first; those missing are skipped.
constexpr const char* kMeshes[] = {"stanford-bunny", "spot", "teapot", "cow", "fandisk"};

struct Figures {  // medians: ms for builds, Mrays/s for rays
  double build = 0, primary = 0, coherent = 0, incoherent = 0;
};

struct MeshRow {
  Figures candela, embree;
  double embree_ao1 = 0;  // rtcOccluded1, for reference
  double sah = 0;
  uint64_t hits = 0, embree_hits = 0;
};

MeshRow bench_mesh(const TraceBenchOptions& o, const scene::Mesh& mesh, int threads) {
  parallel::Executor ex(threads);
  MeshRow row;
  EmbreeMeshPtr peer = embree_build(mesh, threads, nullptr);
  std::vector<double> b[2], p[3], q[3], ao1;
  for (int i = 0; i < o.warmup + o.frames; ++i) {
    Stopwatch sw;
    const trace::MeshAccel built = trace::build_mesh_accel(mesh, trace::AccelKind::Bvh, ex);
    const double ms = sw.milliseconds();
    if (i >= o.warmup) b[0].push_back(ms);
    if (peer && i >= o.warmup) b[1].push_back(embree_rebuild(*peer, mesh));
    if (peer && i < o.warmup) embree_rebuild(*peer, mesh);
    row.sah = built.build.sah_cost;
  }
  const trace::MeshAccel m = trace::build_mesh_accel(mesh, trace::AccelKind::Bvh, ex);
  const BenchCamera cam = bench_camera(m.bounds);
  const AoRange range = ao_range(m.bounds);
  PrimaryHits hits;
  row.hits = bench_primary(m, ex, &hits).hits;
  for (int i = 0; i < o.warmup + o.frames; ++i) {
    const bool keep = i >= o.warmup;
    const RayBenchResult c1 = bench_primary(m, ex, nullptr);
    const RayBenchResult cp = bench_primary_coherent(m, ex);
    if (keep) p[0].push_back(c1.mrays_per_s()), p[2].push_back(cp.mrays_per_s());
    if (peer) {
      const RayBenchResult e1 = embree_primary1(*peer, cam, ex);
      const RayBenchResult e16 = embree_primary16(*peer, cam, ex);
      row.embree_hits = e1.hits;
      if (keep) p[1].push_back(e1.mrays_per_s()), q[2].push_back(e16.mrays_per_s());
    }
    const RayBenchResult ci = bench_incoherent(m, hits, ex);
    if (keep) q[0].push_back(ci.mrays_per_s());
    if (peer) {
      const RayBenchResult e8 = embree_occluded8(*peer, hits, range, ex);
      const RayBenchResult e1 = embree_occluded1(*peer, hits, range, ex);
      if (keep) q[1].push_back(e8.mrays_per_s()), ao1.push_back(e1.mrays_per_s());
    }
  }
  row.candela = {median(b[0]), median(p[0]), median(p[2]), median(q[0])};
  row.embree = {median(b[1]), median(p[1]), median(q[2]), median(q[1])};
  row.embree_ao1 = median(ao1);
  return row;
}

bool load_mesh(const std::string& path, scene::Scene& sc) {
  sc.materials.push_back({});
  if (auto r = io::add_obj(sc, path, scene::kNone, nullptr); !r || sc.meshes.empty()) return false;
  // One mesh however many groups the file has.
  scene::Mesh& all = sc.meshes[0];
  for (size_t k = 1; k < sc.meshes.size(); ++k) {
    const uint32_t base = static_cast<uint32_t>(all.positions.size());
    all.positions.insert(all.positions.end(), sc.meshes[k].positions.begin(),
                         sc.meshes[k].positions.end());
    for (uint32_t i : sc.meshes[k].indices) all.indices.push_back(base + i);
  }
  sc.meshes.resize(1);
  return true;
}

double ratio(double a, double b) {
  return b > 0 ? a / b : 0;
}

}  // namespace

int run_trace_bench(const TraceBenchOptions& o) {
  std::printf(
      "trace bench: %d warm-up + %d measured runs, median reported; candela's runs alternate "
      "with %s\n",
      o.warmup, o.frames,
      embree_present() ? "Embree 3's (MEDIUM build, default flags)" : "no peer (Embree absent)");
  std::printf(
      "  build ms; Mrays/s: primary one at a time (Embree rtcIntersect1), coherent 4x4 packets "
      "(rtcIntersect16), incoherent AO %d a hit (rtcOccluded8; rtcOccluded1 in brackets)\n",
      kIncoherentPerHit);
  std::printf("%-15s %7s %3s %8s %8s %6s %6s | %7s %7s %5s | %7s %7s %5s | %6s %6s %5s [%5s] %6s\n",
              "mesh", "tris", "thr", "build", "embree", "ratio", "SAH", "primary", "embree",
              "ratio", "coher.", "embree", "ratio", "AO", "embree", "ratio", "AO1", "hits");
  int rc = 0;
  for (const char* name : kMeshes) {
    const std::string path = o.data_dir + "/meshes/" + name + ".obj";
    if (!std::filesystem::exists(path)) continue;
    scene::Scene sc;
    if (!load_mesh(path, sc)) {
      std::fprintf(stderr, "bench: cannot load %s\n", path.c_str());
      rc = 1;
      continue;
    }
    for (int t : o.threads) {
      const MeshRow r = bench_mesh(o, sc.meshes[0], t);
      std::printf(
          "%-15s %7zu %3d %8.2f %8.2f %6.2f %6.1f | %7.2f %7.2f %5.2f | %7.2f %7.2f %5.2f | %6.2f "
          "%6.2f %5.2f [%5.2f] %6.4f\n",
          name, sc.meshes[0].triangle_count(), t, r.candela.build, r.embree.build,
          ratio(r.embree.build, r.candela.build), r.sah, r.candela.primary, r.embree.primary,
          ratio(r.candela.primary, r.embree.primary), r.candela.coherent, r.embree.coherent,
          ratio(r.candela.coherent, r.embree.coherent), r.candela.incoherent, r.embree.incoherent,
          ratio(r.candela.incoherent, r.embree.incoherent), r.embree_ao1,
          r.embree_hits ? double(r.hits) / double(r.embree_hits) : 0.0);
      std::fflush(stdout);
    }
  }
  std::printf(
      "  build ratio = Embree's time / candela's (above 1: candela faster); ray ratios = candela / "
      "Embree; hits = candela's primary hits / Embree's\n");
  auto wscene = io::load_scene_file(o.whitted_scene);
  if (!wscene) {
    std::fprintf(stderr, "bench: %s (Whitted figures skipped)\n",
                 wscene.error().to_string().c_str());
    return rc;
  }
  std::printf("%-8s %14s %14s   (%s at %dx%d)\n", "threads", "whitted 1spp s", "whitted 4spp s",
              o.whitted_scene.c_str(), kBenchWidth, kBenchHeight);
  for (int t : o.threads) {
    double w[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      trace::TraceSettings s;
      s.threads = t;
      s.spp = k == 0 ? 1 : 4;
      trace::TraceImage img;
      w[k] = median_ms(o,
                       [&] {
                         Stopwatch sw;
                         (void)trace::render_trace(*wscene, s, kBenchWidth, kBenchHeight, img);
                         return sw.milliseconds();
                       }) /
             1e3;
    }
    std::printf("%-8d %14.3f %14.3f\n", t, w[0], w[1]);
  }
  return rc;
}

namespace {

// Each triangle split in four at its edges' midpoints (shared edges share their midpoint).
scene::Mesh subdivide(const scene::Mesh& in) {
  scene::Mesh out;
  out.positions = in.positions;
  std::unordered_map<uint64_t, uint32_t> mid;
  const auto midpoint = [&](uint32_t a, uint32_t b) {
    const uint64_t key = uint64_t(std::min(a, b)) << 32 | std::max(a, b);
    const auto [it, fresh] = mid.try_emplace(key, static_cast<uint32_t>(out.positions.size()));
    if (fresh) out.positions.push_back((in.positions[a] + in.positions[b]) * 0.5f);
    return it->second;
  };
  for (size_t t = 0; t + 2 < in.indices.size(); t += 3) {
    const uint32_t a = in.indices[t], b = in.indices[t + 1], c = in.indices[t + 2];
    const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    for (uint32_t i : {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca}) out.indices.push_back(i);
  }
  return out;
}

}  // namespace

int run_trace_scaling(const TraceBenchOptions& o) {
  const std::string path = o.data_dir + "/meshes/spot.obj";
  scene::Scene sc;
  if (!load_mesh(path, sc)) {
    std::fprintf(stderr, "bench: cannot load %s\n", path.c_str());
    return 1;
  }
  const int threads = o.threads.empty() ? 2 : o.threads.back();
  std::printf(
      "trace scaling: spot subdivided 0-4 times, %d threads, %d warm-up + %d measured runs, "
      "medians; Mrays/s as the trace bench\n",
      threads, o.warmup, o.frames);
  std::printf("%9s %8s %8s %6s %7s | %7s %7s %5s | %7s %7s %5s | %6s %6s %5s\n", "tris", "build",
              "embree", "ratio", "B/tri", "primary", "embree", "ratio", "packet", "embree", "ratio",
              "AO", "embree", "ratio");
  scene::Mesh mesh = sc.meshes[0];
  for (int level = 0; level <= 4; ++level) {
    if (level > 0) mesh = subdivide(mesh);
    parallel::Executor ex(threads);
    const trace::MeshAccel m = trace::build_mesh_accel(mesh, trace::AccelKind::Bvh, ex);
    const MeshRow r = bench_mesh(o, mesh, threads);
    std::printf(
        "%9zu %8.2f %8.2f %6.2f %7.1f | %7.2f %7.2f %5.2f | %7.2f %7.2f %5.2f | %6.2f %6.2f "
        "%5.2f\n",
        mesh.triangle_count(), r.candela.build, r.embree.build,
        ratio(r.embree.build, r.candela.build), double(m.bytes()) / double(m.size()),
        r.candela.primary, r.embree.primary, ratio(r.candela.primary, r.embree.primary),
        r.candela.coherent, r.embree.coherent, ratio(r.candela.coherent, r.embree.coherent),
        r.candela.incoherent, r.embree.incoherent,
        ratio(r.candela.incoherent, r.embree.incoherent));
    std::fflush(stdout);
  }
  std::printf("  B/tri: bytes of candela's nodes, blocks and lane indices per kept triangle\n");
  return 0;
}

int run_trace_verify(const std::string& data_dir, int threads) {
  const std::string bunny = data_dir + "/meshes/stanford-bunny.obj";
  scene::Scene sc;
  sc.materials.push_back({});
  if (auto r = io::add_obj(sc, bunny, scene::kNone, nullptr); !r || sc.meshes.empty()) {
    std::fprintf(stderr, "bench: cannot load %s\n", bunny.c_str());
    return 1;
  }
  parallel::Executor ex(threads);
  const AccelAgreement a = verify_accels(sc.meshes[0], 100000, 1, ex);
  std::printf(
      "trace verify: %llu rays on the bunny, %llu hit; BVH %.0f ms, grid %.0f ms, brute force %.0f "
      "ms, kd-tree %.0f ms\n"
      "  nearest (t, triangle) mismatches %llu, any-hit mismatches %llu: %s\n",
      (unsigned long long)a.rays, (unsigned long long)a.hits, a.ms[0], a.ms[1], a.ms[2], a.ms[3],
      (unsigned long long)a.nearest_mismatches, (unsigned long long)a.any_mismatches,
      a.nearest_mismatches + a.any_mismatches == 0 ? "all agree" : "MISMATCH");
  return a.nearest_mismatches + a.any_mismatches == 0 ? 0 : 1;
}

}  // namespace candela::bench
