// The reference ray workloads on one mesh, so the figures compare with other tracers:
//   primary: 1920x1080, one ray per pixel, camera from the mesh's box (centre C, half-size E):
//     fwd = (0,0,-1), up = (0,1,0), right = norm(fwd x up), up' = right x fwd, ty = tan 20 deg,
//     tx = ty 16/9, ext(a) = sum |E_i a_i|,
//     distance = ext(fwd) + 1.05 max(ext(up') / ty, ext(right) / tx), eye = C - fwd distance,
//     pixel (x, y), y = 0 the top row: dir = norm(fwd + (2(x+1/2)/W - 1) tx right
//                                                + (1 - 2(y+1/2)/H) ty up');
//     ray generation is timed with the traversal.
//   incoherent: for every primary hit, 8 cosine-weighted any-hit rays about the geometric
//     normal (facing the camera) from the hit point, over t in [1e-4 D, 0.1 D], D the box
//     diagonal. Directions come from SampleRng(pixel, ray index), so runs repeat exactly.
//   verify (the full agreement check, too slow for a test): seeded random rays between
//     random points of the mesh's box enlarged by 1.2 (odd rays: a random direction instead), so
//     they start inside and outside, graze and miss; BVH, grid and brute force must return the
//     same nearest (t, triangle) and the same any-hit answer (t_max 1.5 t of the hit, else 1).
#pragma once
#include <cstdint>
#include <vector>

#include "parallel/parallel_for.h"
#include "trace/accel/mesh_accel.h"

namespace candela::bench {

constexpr int kBenchWidth = 1920, kBenchHeight = 1080;
constexpr int kIncoherentPerHit = 8;

struct PrimaryHits {
  std::vector<Vec3> p, n;  // per pixel; n zero where the ray missed
};

// The camera above, for any tracer (the peers in bench/ trace the same rays).
struct BenchCamera {
  Vec3 eye, fwd, right, up;
  float tx, ty;
};
BenchCamera bench_camera(const Bounds3& mesh_bounds);
// Unit direction of pixel (x, y), y = 0 the top row.
Vec3 primary_direction(const BenchCamera& c, int x, int y);
// Incoherent ray k of pixel (x, y) about the hit's geometric normal n (facing the camera); the
// ray starts at p + d t_lo and reaches t_hi - t_lo (ao_range).
Vec3 incoherent_direction(Vec3 n, uint32_t x, uint32_t y, uint32_t k);
struct AoRange {
  float t_lo, t_hi;
};
AoRange ao_range(const Bounds3& mesh_bounds);

struct RayBenchResult {
  uint64_t rays = 0, hits = 0;
  double ms = 0;
  double mrays_per_s() const { return ms > 0 ? rays / (ms * 1e3) : 0; }
};

// Traces the primary rays; fills `hits` when given (untimed bookkeeping is cheap: two stores).
RayBenchResult bench_primary(const trace::MeshAccel& m, parallel::Executor& ex, PrimaryHits* hits);
// The same rays in 4x4-pixel tiles (Embree's rtcIntersect16 packets), traced as coherent
// packets where the tracer has them (candela: intersect_mesh_packet).
RayBenchResult bench_primary_coherent(const trace::MeshAccel& m, parallel::Executor& ex);
RayBenchResult bench_incoherent(const trace::MeshAccel& m, const PrimaryHits& hits,
                                parallel::Executor& ex);

struct AccelAgreement {
  uint64_t rays = 0, hits = 0;
  uint64_t nearest_mismatches = 0;  // rays where some structure's (hit?, t, triangle) differs
  uint64_t any_mismatches = 0;      // rays where some structure's any-hit answer differs
  double ms[4] = {0, 0, 0, 0};      // nearest + any-hit query time: BVH, grid, brute force, kd
};
AccelAgreement verify_accels(const scene::Mesh& mesh, uint64_t rays, uint32_t seed,
                             parallel::Executor& ex);

}  // namespace candela::bench
