// The reference ray workloads (see ray_bench.h). Rows are handed out in chunks by the executor;
// counts are per row and summed afterwards.
#include "ray_bench.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

#include "core/rng.h"
#include "core/timer.h"

namespace candela::bench {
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

Vec3 primary_direction(const BenchCamera& c, int x, int y) {
  const float sy = (1 - 2 * (static_cast<float>(y) + 0.5f) / kBenchHeight) * c.ty;
  const float sx = (2 * (static_cast<float>(x) + 0.5f) / kBenchWidth - 1) * c.tx;
  return normalize(c.fwd + c.right * sx + c.up * sy);
}

Vec3 incoherent_direction(Vec3 n, uint32_t x, uint32_t y, uint32_t k) {
  Vec3 b1, b2;
  orthonormal_basis(n, b1, b2);
  SampleRng rng = SampleRng::make(x, y, k, 1);
  // Cosine-weighted hemisphere by Malley's method: a uniform disc point lifted up.
  const float r = std::sqrt(rng.next()), phi = 2 * kPi * rng.next();
  const float dx = r * std::cos(phi), dy = r * std::sin(phi);
  return b1 * dx + b2 * dy + n * std::sqrt(std::max(0.0f, 1 - dx * dx - dy * dy));
}

AoRange ao_range(const Bounds3& b) {
  const float diag = length(b.diagonal());
  return {1e-4f * diag, 0.1f * diag};
}

RayBenchResult bench_primary(const trace::MeshAccel& m, parallel::Executor& ex, PrimaryHits* hits) {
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
      for (int x = 0; x < kBenchWidth; ++x) {
        const Vec3 d = primary_direction(c, x, static_cast<int>(y));
        trace::MeshHit h;
        if (!trace::intersect_mesh(m, trace::make_mesh_ray(c.eye, d), h)) continue;
        ++n;
        if (hits) {
          const size_t i = y * kBenchWidth + size_t(x);
          const Vec3 v0 = m.vertex(h.slot, 0), v1 = m.vertex(h.slot, 1), v2 = m.vertex(h.slot, 2);
          Vec3 ng = normalize(cross(v1 - v0, v2 - v0));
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

RayBenchResult bench_primary_coherent(const trace::MeshAccel& m, parallel::Executor& ex) {
  constexpr int kTile = 4;
  constexpr int rows = kBenchHeight / kTile;
  const BenchCamera c = bench_camera(m.bounds);
  std::vector<uint32_t> row_hits(rows, 0);
  Stopwatch sw;
  ex.parallel_for(rows, 1, [&](size_t r0, size_t r1) {
    for (size_t r = r0; r < r1; ++r) {
      uint32_t n = 0;
      for (int x0 = 0; x0 < kBenchWidth; x0 += kTile) {
        Vec3 o[kTile * kTile], d[kTile * kTile];
        trace::MeshHit h[kTile * kTile];
        for (int k = 0; k < kTile * kTile; ++k) {
          const int x = x0 + k % kTile, y = static_cast<int>(r) * kTile + k / kTile;
          o[k] = c.eye, d[k] = primary_direction(c, x, y);
        }
        n += static_cast<uint32_t>(
            std::popcount(trace::intersect_mesh_packet(m, o, d, kTile * kTile, h)));
      }
      row_hits[r] = n;
    }
  });
  RayBenchResult out;
  out.ms = sw.milliseconds();
  out.rays = uint64_t(kBenchWidth) * kBenchHeight;
  for (uint32_t n : row_hits) out.hits += n;
  return out;
}

RayBenchResult bench_incoherent(const trace::MeshAccel& m, const PrimaryHits& hits,
                                parallel::Executor& ex) {
  const AoRange range = ao_range(m.bounds);
  std::vector<uint64_t> row_rays(kBenchHeight, 0), row_hits(kBenchHeight, 0);
  Stopwatch sw;
  ex.parallel_for(kBenchHeight, 4, [&](size_t y0, size_t y1) {
    for (size_t y = y0; y < y1; ++y) {
      uint64_t rays = 0, hit = 0;
      for (int x = 0; x < kBenchWidth; ++x) {
        const size_t i = y * kBenchWidth + size_t(x);
        const Vec3 n = hits.n[i];
        if (n.x == 0 && n.y == 0 && n.z == 0) continue;
        for (uint32_t k = 0; k < kIncoherentPerHit; ++k) {
          const Vec3 d =
              incoherent_direction(n, static_cast<uint32_t>(x), static_cast<uint32_t>(y), k);
          ++rays;
          hit += trace::occluded_mesh(m, trace::make_mesh_ray(hits.p[i] + d * range.t_lo, d),
                                      range.t_hi - range.t_lo);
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

AccelAgreement verify_accels(const scene::Mesh& mesh, uint64_t rays, uint32_t seed,
                             parallel::Executor& ex) {
  constexpr int kStructures = 4;
  const trace::MeshAccel accel[kStructures] = {
      trace::build_mesh_accel(mesh, trace::AccelKind::Bvh, ex),
      trace::build_mesh_accel(mesh, trace::AccelKind::Grid, ex),
      trace::build_mesh_accel(mesh, trace::AccelKind::None, ex),
      trace::build_mesh_accel(mesh, trace::AccelKind::Kd, ex)};
  const Vec3 c = accel[0].bounds.center(), e = accel[0].bounds.diagonal() * 0.6f;
  const auto make_ray = [&](uint64_t i) {
    SampleRng rng =
        SampleRng::make(static_cast<uint32_t>(i), static_cast<uint32_t>(i >> 32), 0, seed);
    const auto point = [&] {
      const float x = 2 * rng.next() - 1, y = 2 * rng.next() - 1, z = 2 * rng.next() - 1;
      return c + Vec3{x * e.x, y * e.y, z * e.z};
    };
    const Vec3 o = point();
    Vec3 d = point() - o;
    if (i % 2) {  // uniform direction
      const float z = 1 - 2 * rng.next(), phi = 2 * kPi * rng.next();
      const float r = std::sqrt(std::max(0.0f, 1 - z * z));
      d = {r * std::cos(phi), r * std::sin(phi), z};
    }
    if (!(dot(d, d) > 0)) d = {0, 0, 1};
    return std::pair{o, normalize(d)};
  };
  // Results per ray and structure, then compared.
  struct Answer {
    float t;
    uint32_t triangle;
    bool any;
  };
  std::vector<Answer> answers[kStructures];
  AccelAgreement out;
  out.rays = rays;
  for (int k = 0; k < kStructures; ++k) {
    answers[k].resize(rays);
    Stopwatch sw;
    ex.parallel_for(rays, 256, [&](size_t lo, size_t hi) {
      for (size_t i = lo; i < hi; ++i) {
        const auto [o, d] = make_ray(i);
        const trace::MeshRay r = trace::make_mesh_ray(o, d);
        trace::MeshHit h;
        const bool found = trace::intersect_mesh(accel[k], r, h);
        const float t_max = found ? h.tri.t * 1.5f : 1.0f;
        answers[k][i] = {found ? h.tri.t : trace::kInfinity, found ? h.triangle : trace::kNoHit,
                         trace::occluded_mesh(accel[k], r, t_max)};
      }
    });
    out.ms[k] = sw.milliseconds();
  }
  for (size_t i = 0; i < rays; ++i) {
    const Answer& b = answers[0][i];
    out.hits += b.triangle != trace::kNoHit;
    for (int k = 1; k < kStructures; ++k) {
      const Answer& a = answers[k][i];
      // The any-hit bound comes from each structure's own nearest hit, so compare it only
      // where the nearest hits agree.
      if (a.t != b.t || a.triangle != b.triangle) {
        ++out.nearest_mismatches;
        break;
      }
      if (a.any != b.any) {
        ++out.any_mismatches;
        break;
      }
    }
  }
  return out;
}

}  // namespace candela::bench
