// The reference ray workloads (see ray_bench.h). Rows are handed out in chunks by the executor;
// counts are per row and summed afterwards.
#include "trace/ray_bench.h"

#include <cmath>

#include "core/timer.h"
#include "trace/sampling/rng.h"

namespace candela::trace {
namespace {

struct BenchCamera {
  Vec3 eye, fwd, right, up;
  float tx, ty;
};

BenchCamera bench_camera(const Bounds3& b) {
  BenchCamera c;
  const Vec3 center = b.center(), e = b.diagonal() * 0.5f;
  c.fwd = {0, 0, -1};
  c.right = normalize(cross(c.fwd, Vec3{0, 1, 0}));
  c.up = cross(c.right, c.fwd);
  c.ty = std::tan(radians(20));
  c.tx = c.ty * 16.0f / 9.0f;
  const auto ext = [&](Vec3 a) {
    return std::fabs(e.x * a.x) + std::fabs(e.y * a.y) + std::fabs(e.z * a.z);
  };
  const float dist = ext(c.fwd) + 1.05f * std::max(ext(c.up) / c.ty, ext(c.right) / c.tx);
  c.eye = center - c.fwd * dist;
  return c;
}

// An orthonormal basis around unit n (Duff et al. 2017, "Building an orthonormal basis,
// revisited").
void basis(Vec3 n, Vec3& b1, Vec3& b2) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float b = n.x * n.y * a;
  b1 = {1 + sign * n.x * n.x * a, sign * b, -sign * n.x};
  b2 = {b, sign + n.y * n.y * a, -n.y};
}

}  // namespace

RayBenchResult bench_primary(const MeshAccel& m, parallel::Executor& ex, PrimaryHits* hits) {
  const BenchCamera c = bench_camera(m.bounds);
  std::vector<uint32_t> row_hits(kBenchHeight, 0);
  if (hits) {
    hits->p.assign(size_t(kBenchWidth) * kBenchHeight, Vec3{});
    hits->n.assign(size_t(kBenchWidth) * kBenchHeight, Vec3{});
  }
  Stopwatch sw;
  ex.parallel_for(kBenchHeight, 4, [&](size_t y0, size_t y1) {
    for (size_t y = y0; y < y1; ++y) {
      uint32_t n = 0;
      const float sy = (1 - 2 * (static_cast<float>(y) + 0.5f) / kBenchHeight) * c.ty;
      for (int x = 0; x < kBenchWidth; ++x) {
        const float sx = (2 * (static_cast<float>(x) + 0.5f) / kBenchWidth - 1) * c.tx;
        const Vec3 d = normalize(c.fwd + c.right * sx + c.up * sy);
        MeshHit h;
        if (!intersect_mesh(m, make_mesh_ray(c.eye, d), h)) continue;
        ++n;
        if (hits) {
          const size_t i = y * kBenchWidth + size_t(x);
          const Vec3* v = &m.vertices[3 * size_t(h.slot)];
          Vec3 ng = normalize(cross(v[1] - v[0], v[2] - v[0]));
          if (dot(ng, d) > 0) ng = -ng;
          hits->p[i] = c.eye + d * h.tri.t;
          hits->n[i] = ng;
        }
      }
      row_hits[y] = n;
    }
  });
  RayBenchResult r;
  r.ms = sw.milliseconds();
  r.rays = uint64_t(kBenchWidth) * kBenchHeight;
  for (uint32_t n : row_hits) r.hits += n;
  return r;
}

RayBenchResult bench_incoherent(const MeshAccel& m, const PrimaryHits& hits, parallel::Executor& ex) {
  const float diag = length(m.bounds.diagonal());
  const float t_lo = 1e-4f * diag, t_hi = 0.1f * diag;
  std::vector<uint64_t> row_rays(kBenchHeight, 0), row_hits(kBenchHeight, 0);
  Stopwatch sw;
  ex.parallel_for(kBenchHeight, 4, [&](size_t y0, size_t y1) {
    for (size_t y = y0; y < y1; ++y) {
      uint64_t rays = 0, hit = 0;
      for (int x = 0; x < kBenchWidth; ++x) {
        const size_t i = y * kBenchWidth + size_t(x);
        const Vec3 n = hits.n[i];
        if (n.x == 0 && n.y == 0 && n.z == 0) continue;
        Vec3 b1, b2;
        basis(n, b1, b2);
        for (uint32_t k = 0; k < kIncoherentPerHit; ++k) {
          SampleRng rng = SampleRng::make(static_cast<uint32_t>(x), static_cast<uint32_t>(y), k, 1);
          // Cosine-weighted hemisphere by Malley's method: a uniform disc point lifted up.
          const float r = std::sqrt(rng.next()), phi = 2 * kPi * rng.next();
          const float dx = r * std::cos(phi), dy = r * std::sin(phi);
          const Vec3 d = b1 * dx + b2 * dy + n * std::sqrt(std::max(0.0f, 1 - dx * dx - dy * dy));
          ++rays;
          hit += occluded_mesh(m, make_mesh_ray(hits.p[i] + d * t_lo, d), t_hi - t_lo);
        }
      }
      row_rays[y] = rays;
      row_hits[y] = hit;
    }
  });
  RayBenchResult r;
  r.ms = sw.milliseconds();
  for (size_t y = 0; y < row_rays.size(); ++y) r.rays += row_rays[y], r.hits += row_hits[y];
  return r;
}

}  // namespace candela::trace
