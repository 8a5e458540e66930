// The Embree peer (see embree_peer.h). Rows of pixels are handed out by the same executor as
// candela's rays, so both tracers run on the same threads; Embree's own task scheduler is used
// only by its build (the device's "threads" setting).
#include "embree_peer.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/timer.h"

namespace candela::bench {

struct EmbreeMesh {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
};

void EmbreeMeshDelete::operator()(EmbreeMesh* m) const {
  if (m->scene) rtcReleaseScene(m->scene);
  if (m->device) rtcReleaseDevice(m->device);
  delete m;
}

bool embree_present() {
  return true;
}

namespace {

RTCScene commit_scene(RTCDevice device, const scene::Mesh& mesh) {
  const size_t nv = mesh.positions.size();
  std::vector<uint32_t> kept;
  kept.reserve(mesh.indices.size());
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t* i = &mesh.indices[3 * t];
    if (i[0] < nv && i[1] < nv && i[2] < nv) kept.insert(kept.end(), i, i + 3);
  }
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_MEDIUM);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
  for (size_t i = 0; i < nv; ++i)
    v[3 * i] = mesh.positions[i].x, v[3 * i + 1] = mesh.positions[i].y,
          v[3 * i + 2] = mesh.positions[i].z;
  auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), kept.size() / 3));
  std::copy(kept.begin(), kept.end(), idx);
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene);
  return scene;
}

void init_ray(RTCRay& r, Vec3 o, Vec3 d, float t_far) {
  r.org_x = o.x, r.org_y = o.y, r.org_z = o.z;
  r.dir_x = d.x, r.dir_y = d.y, r.dir_z = d.z;
  r.tnear = 0;
  r.tfar = t_far;
  r.time = 0;
  r.mask = ~0u;
  r.id = 0;
  r.flags = 0;
}

template <int K, class Packet>
void init_packet(Packet& p, int lane, Vec3 o, Vec3 d, float t_far) {
  p.org_x[lane] = o.x, p.org_y[lane] = o.y, p.org_z[lane] = o.z;
  p.dir_x[lane] = d.x, p.dir_y[lane] = d.y, p.dir_z[lane] = d.z;
  p.tnear[lane] = 0;
  p.tfar[lane] = t_far;
  p.time[lane] = 0;
  p.mask[lane] = ~0u;
  p.id[lane] = 0;
  p.flags[lane] = 0;
}

RayBenchResult sum_rows(const std::vector<uint64_t>& rays, const std::vector<uint64_t>& hits,
                        double ms) {
  RayBenchResult r;
  r.ms = ms;
  for (size_t i = 0; i < rays.size(); ++i) r.rays += rays[i], r.hits += hits[i];
  return r;
}

}  // namespace

EmbreeMeshPtr embree_build(const scene::Mesh& mesh, int threads, double* build_ms) {
  EmbreeMeshPtr m(new EmbreeMesh);
  m->device = rtcNewDevice(("threads=" + std::to_string(threads)).c_str());
  const double ms = embree_rebuild(*m, mesh);
  if (build_ms) *build_ms = ms;
  return m;
}

double embree_rebuild(EmbreeMesh& m, const scene::Mesh& mesh) {
  if (m.scene) rtcReleaseScene(m.scene);
  Stopwatch sw;
  m.scene = commit_scene(m.device, mesh);
  return sw.milliseconds();
}

RayBenchResult embree_primary1(const EmbreeMesh& m, const BenchCamera& c, parallel::Executor& ex) {
  std::vector<uint64_t> rays(kBenchHeight, 0), hits(kBenchHeight, 0);
  Stopwatch sw;
  ex.parallel_for(kBenchHeight, 4, [&](size_t y0, size_t y1) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (size_t y = y0; y < y1; ++y) {
      uint64_t n = 0;
      for (int x = 0; x < kBenchWidth; ++x) {
        RTCRayHit rh;
        init_ray(rh.ray, c.eye, primary_direction(c, x, static_cast<int>(y)), INFINITY);
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(m.scene, &ctx, &rh);
        n += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
      rays[y] = kBenchWidth;
      hits[y] = n;
    }
  });
  return sum_rows(rays, hits, sw.milliseconds());
}

RayBenchResult embree_primary16(const EmbreeMesh& m, const BenchCamera& c, parallel::Executor& ex) {
  constexpr int kTile = 4;  // 4x4 pixels a packet
  constexpr int rows = kBenchHeight / kTile;
  static_assert(kBenchWidth % kTile == 0 && kBenchHeight % kTile == 0);
  std::vector<uint64_t> rays(rows, 0), hits(rows, 0);
  Stopwatch sw;
  ex.parallel_for(rows, 1, [&](size_t r0, size_t r1) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) int valid[16];
    for (int& v : valid) v = -1;
    for (size_t r = r0; r < r1; ++r) {
      uint64_t n = 0;
      for (int x0 = 0; x0 < kBenchWidth; x0 += kTile) {
        alignas(64) RTCRayHit16 p;
        for (int k = 0; k < 16; ++k) {
          const int x = x0 + k % kTile, y = static_cast<int>(r) * kTile + k / kTile;
          init_packet<16>(p.ray, k, c.eye, primary_direction(c, x, y), INFINITY);
          p.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, m.scene, &ctx, &p);
        for (int k = 0; k < 16; ++k) n += p.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
      }
      rays[r] = uint64_t(kBenchWidth) * kTile;
      hits[r] = n;
    }
  });
  return sum_rows(rays, hits, sw.milliseconds());
}

RayBenchResult embree_occluded8(const EmbreeMesh& m, const PrimaryHits& ph, AoRange range,
                                parallel::Executor& ex) {
  static_assert(kIncoherentPerHit == 8);
  std::vector<uint64_t> rays(kBenchHeight, 0), hits(kBenchHeight, 0);
  Stopwatch sw;
  ex.parallel_for(kBenchHeight, 4, [&](size_t y0, size_t y1) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    alignas(32) int valid[8];
    for (int& v : valid) v = -1;
    for (size_t y = y0; y < y1; ++y) {
      uint64_t nr = 0, nh = 0;
      for (int x = 0; x < kBenchWidth; ++x) {
        const size_t i = y * kBenchWidth + size_t(x);
        const Vec3 n = ph.n[i];
        if (n.x == 0 && n.y == 0 && n.z == 0) continue;
        alignas(32) RTCRay8 p;
        for (uint32_t k = 0; k < 8; ++k) {
          const Vec3 d =
              incoherent_direction(n, static_cast<uint32_t>(x), static_cast<uint32_t>(y), k);
          init_packet<8>(p, static_cast<int>(k), ph.p[i] + d * range.t_lo, d,
                         range.t_hi - range.t_lo);
        }
        rtcOccluded8(valid, m.scene, &ctx, &p);
        for (int k = 0; k < 8; ++k) nh += p.tfar[k] == -INFINITY;
        nr += 8;
      }
      rays[y] = nr;
      hits[y] = nh;
    }
  });
  return sum_rows(rays, hits, sw.milliseconds());
}

RayBenchResult embree_occluded1(const EmbreeMesh& m, const PrimaryHits& ph, AoRange range,
                                parallel::Executor& ex) {
  std::vector<uint64_t> rays(kBenchHeight, 0), hits(kBenchHeight, 0);
  Stopwatch sw;
  ex.parallel_for(kBenchHeight, 4, [&](size_t y0, size_t y1) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (size_t y = y0; y < y1; ++y) {
      uint64_t nr = 0, nh = 0;
      for (int x = 0; x < kBenchWidth; ++x) {
        const size_t i = y * kBenchWidth + size_t(x);
        const Vec3 n = ph.n[i];
        if (n.x == 0 && n.y == 0 && n.z == 0) continue;
        for (uint32_t k = 0; k < kIncoherentPerHit; ++k) {
          const Vec3 d =
              incoherent_direction(n, static_cast<uint32_t>(x), static_cast<uint32_t>(y), k);
          RTCRay r;
          init_ray(r, ph.p[i] + d * range.t_lo, d, range.t_hi - range.t_lo);
          rtcOccluded1(m.scene, &ctx, &r);
          nh += r.tfar == -INFINITY;
          ++nr;
        }
      }
      rays[y] = nr;
      hits[y] = nh;
    }
  });
  return sum_rows(rays, hits, sw.milliseconds());
}

}  // namespace candela::bench
