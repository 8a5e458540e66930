// Per-mesh acceleration (see mesh_accel.h): validation, build, the blocks, and the query
// dispatch. The BVH and brute-force queries run the SIMD kernels of the build's target
// (wide_traverse.h); the grid and kd-tree walks test their cells' lanes with the scalar test, which
// every kernel lane reproduces bit for bit. Validation and block filling run over fixed chunks of
// triangles, concatenated in order, so the result is the same for any thread count.
#include "trace/accel/mesh_accel.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>

#include "core/timer.h"

namespace candela::trace {
namespace {

constexpr size_t kChunk = 16384;

struct Kept {
  std::vector<uint32_t> triangles;
  std::vector<Bounds3> boxes;
  size_t invalid = 0, degenerate = 0;
};

// Finite: the exponent is not all ones (inf, NaN).
inline bool finite_point(Vec3 p) {
  const auto finite = [](float x) {
    return (std::bit_cast<uint32_t>(x) & 0x7f800000u) != 0x7f800000u;
  };
  return finite(p.x) && finite(p.y) && finite(p.z);
}

Kept validate(const scene::Mesh& mesh, size_t begin, size_t end) {
  Kept k;
  k.triangles.reserve(end - begin);
  k.boxes.reserve(end - begin);
  const size_t nv = mesh.positions.size();
  for (size_t t = begin; t < end; ++t) {
    const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1],
                   i2 = mesh.indices[3 * t + 2];
    if (i0 >= nv || i1 >= nv || i2 >= nv) {
      ++k.invalid;
      continue;
    }
    const Vec3 p0 = mesh.positions[i0], p1 = mesh.positions[i1], p2 = mesh.positions[i2];
    if (!finite_point(p0) || !finite_point(p1) || !finite_point(p2)) {
      ++k.invalid;
      continue;
    }
    const Vec3 c = cross(p1 - p0, p2 - p0);
    if (!(dot(c, c) > 0)) {  // zero (or underflowing) area: no ray can hit it
      ++k.degenerate;
      continue;
    }
    // Finite values: plain comparisons instead of std::fmin/fmax (calls into libm).
    const auto lo = [](float a, float b, float c) { return std::min(std::min(a, b), c); };
    const auto hi = [](float a, float b, float c) { return std::max(std::max(a, b), c); };
    k.boxes.push_back({{lo(p0.x, p1.x, p2.x), lo(p0.y, p1.y, p2.y), lo(p0.z, p1.z, p2.z)},
                       {hi(p0.x, p1.x, p2.x), hi(p0.y, p1.y, p2.y), hi(p0.z, p1.z, p2.z)}});
    k.triangles.push_back(static_cast<uint32_t>(t));
  }
  return k;
}

// Lane `lane` of the blocks holds mesh triangle t.
void fill_lane(MeshAccel& m, const scene::Mesh& mesh, size_t lane, uint32_t t) {
  const uint32_t* idx = &mesh.indices[3 * size_t(t)];
  set_triangle4_lane(m.blocks[lane / 4], static_cast<int>(lane % 4), mesh.positions[idx[0]],
                     mesh.positions[idx[1]], mesh.positions[idx[2]]);
  m.triangles[lane] = t;
}

// Tests lanes `items` (or slots first.. first + count) with the scalar test, nearest first.
bool test_lanes(const MeshAccel& m, const TriangleRay& r, const uint32_t* items, uint32_t count,
                MeshHit& hit) {
  bool found = false;
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t slot = items[k];
    float p[9];
    triangle4_lane(m.blocks[slot / 4], static_cast<int>(slot % 4), p);
    TriangleHit h;
    if (intersect_triangle(r, p, tie_bound(hit.tri.t), h))
      found |= take_hit(h, m.triangles[slot], slot, hit);
  }
  return found;
}

bool any_lane(const MeshAccel& m, const TriangleRay& r, const uint32_t* items, uint32_t count,
              float t_max) {
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t slot = items[k];
    float p[9];
    triangle4_lane(m.blocks[slot / 4], static_cast<int>(slot % 4), p);
    TriangleHit h;
    if (intersect_triangle(r, p, t_max, h)) return true;
  }
  return false;
}

}  // namespace

size_t MeshAccel::bytes() const {
  return blocks.size() * sizeof(Triangle4) + triangles.size() * sizeof(uint32_t) +
         bvh.nodes.size() * sizeof(WideNode) +
         (grid.cell_start.size() + grid.items.size()) * sizeof(uint32_t) +
         kd.nodes.size() * sizeof(KdNode) + kd.items.size() * sizeof(uint32_t);
}

MeshAccel build_mesh_accel(const scene::Mesh& mesh, AccelKind kind, parallel::Executor& executor) {
  Stopwatch sw;
  MeshAccel m;
  m.kind = kind;
  m.kernels = &accel_kernels();
  const size_t n = mesh.triangle_count();
  const size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<Kept> parts(chunks);
  executor.parallel_for(chunks, 1, [&](size_t lo, size_t hi) {
    for (size_t c = lo; c < hi; ++c)
      parts[c] = validate(mesh, c * kChunk, std::min(n, (c + 1) * kChunk));
  });
  std::vector<uint32_t> kept;
  std::vector<Bounds3> boxes;
  kept.reserve(n);
  boxes.reserve(n);
  for (Kept& p : parts) {
    kept.insert(kept.end(), p.triangles.begin(), p.triangles.end());
    boxes.insert(boxes.end(), p.boxes.begin(), p.boxes.end());
    m.dropped_invalid += p.invalid;
    m.dropped_degenerate += p.degenerate;
    p = Kept{};
  }
  m.kept = kept.size();
  for (const Bounds3& b : boxes)
    for (int a = 0; a < 3; ++a)
      m.bounds.lo[a] = std::min(m.bounds.lo[a], b.lo[a]),
      m.bounds.hi[a] = std::max(m.bounds.hi[a], b.hi[a]);
  if (kind == AccelKind::Bvh) {
    const Bvh bvh = build_bvh(boxes, executor, &m.build, kMeshLeaves);
    boxes = {};
    m.bvh = make_wide_bvh(bvh);
    const size_t lanes = m.bvh.lanes.size();
    m.blocks.resize(lanes / 4);
    m.triangles.resize(lanes);
    executor.parallel_for(lanes, kChunk, [&](size_t lo, size_t hi) {
      for (size_t l = lo; l < hi; ++l) fill_lane(m, mesh, l, kept[bvh.order[m.bvh.lanes[l]]]);
    });
    m.bvh.lanes = {};
  } else {
    const size_t lanes = 4 * size_t(triangle4_blocks(static_cast<uint32_t>(m.kept)));
    m.blocks.resize(lanes / 4);
    m.triangles.resize(lanes);
    for (size_t l = 0; l < lanes; ++l) fill_lane(m, mesh, l, kept[std::min(l, m.kept - 1)]);
    if (kind == AccelKind::Grid || kind == AccelKind::Kd) {
      std::vector<Vec3> v(3 * m.kept);
      for (size_t i = 0; i < m.kept; ++i)
        for (int k = 0; k < 3; ++k) v[3 * i + k] = m.vertex(static_cast<uint32_t>(i), k);
      if (kind == AccelKind::Grid) {
        m.grid = build_grid(v);
      } else {
        m.kd = build_kd_tree(v);
        m.build.nodes = m.kd.stats.nodes;
        m.build.leaves = m.kd.stats.leaves;
        m.build.max_depth = m.kd.stats.max_depth;
        m.build.sah_cost = m.kd.stats.sah_cost;
      }
    }
  }
  m.build.ms = sw.milliseconds();
  return m;
}

bool intersect_mesh(const MeshAccel& m, const MeshRay& r, MeshHit& hit) {
  switch (m.kind) {
    case AccelKind::Bvh:
      return m.kernels->intersect(m, r, hit);
    case AccelKind::Grid: {
      bool found = false;
      walk_grid(m.grid, r.o, r.d, hit.tri.t, [&](const uint32_t* items, uint32_t count) {
        found |= test_lanes(m, r.tri, items, count, hit);
        return false;
      });
      return found;
    }
    case AccelKind::Kd: {
      bool found = false;
      walk_kd(m.kd, r.o, r.d, hit.tri.t, [&](const uint32_t* items, uint32_t count) {
        found |= test_lanes(m, r.tri, items, count, hit);
        return false;
      });
      return found;
    }
    case AccelKind::None:
      return m.kernels->intersect_blocks(m, r, 0, m.block_count(), hit);
  }
  return false;
}

unsigned intersect_mesh_packet(const MeshAccel& m, const MeshRay* rays, int count, MeshHit* hits) {
  assert(count <= 32);
  bool together = m.kind == AccelKind::Bvh && count > 1 && count <= kPacketRays;
  for (int i = 1; together && i < count; ++i) {
    for (int a = 0; a < 3; ++a) together &= rays[i].box.near[a] == rays[0].box.near[a];
    together &= rays[i].tri.kx == rays[0].tri.kx && rays[i].tri.ky == rays[0].tri.ky;
  }
  if (together) {
    PacketRays pr;
    pr.count = count;
    pr.kx = rays[0].tri.kx, pr.ky = rays[0].tri.ky, pr.kz = rays[0].tri.kz;
    for (int a = 0; a < 3; ++a) pr.near[a] = rays[0].box.near[a], pr.far[a] = rays[0].box.far[a];
    for (int i = 0; i < kPacketRays; ++i) {
      const MeshRay& r = rays[i < count ? i : 0];
      for (int a = 0; a < 3; ++a) {
        pr.inv[a][i] = r.box.inv_d[a];
        pr.near_offset[a][i] = r.box.near_offset[a];
        pr.far_offset[a][i] = r.box.far_offset[a];
        pr.o[a][i] = r.tri.o[a];
      }
      pr.ox[i] = r.tri.ox, pr.oy[i] = r.tri.oy, pr.oz[i] = r.tri.oz;
      pr.sx[i] = r.tri.sx, pr.sy[i] = r.tri.sy, pr.sz[i] = r.tri.sz;
    }
    return m.kernels->intersect_packet(m, pr, hits);
  }
  unsigned found = 0;
  for (int i = 0; i < count; ++i)
    if (intersect_mesh(m, rays[i], hits[i])) found |= 1u << i;
  return found;
}

unsigned intersect_mesh_packet(const MeshAccel& m, const Vec3* o, const Vec3* d, int count,
                               MeshHit* hits) {
  assert(count <= 32);
  if (m.kind == AccelKind::Bvh && count <= kPacketRays)
    return m.kernels->intersect_packet_from(m, o, d, count, hits);
  unsigned found = 0;
  for (int i = 0; i < count; ++i)
    if (intersect_mesh(m, make_mesh_ray(o[i], d[i]), hits[i])) found |= 1u << i;
  return found;
}

bool occluded_mesh(const MeshAccel& m, const MeshRay& r, float t_max) {
  switch (m.kind) {
    case AccelKind::Bvh:
      return m.kernels->occluded(m, r, t_max);
    case AccelKind::Grid: {
      bool hit = false;
      walk_grid(m.grid, r.o, r.d, t_max, [&](const uint32_t* items, uint32_t count) {
        return hit = any_lane(m, r.tri, items, count, t_max);
      });
      return hit;
    }
    case AccelKind::Kd: {
      bool hit = false;
      walk_kd(m.kd, r.o, r.d, t_max, [&](const uint32_t* items, uint32_t count) {
        return hit = any_lane(m, r.tri, items, count, t_max);
      });
      return hit;
    }
    case AccelKind::None:
      return m.kernels->occluded_blocks(m, r, 0, m.block_count(), t_max);
  }
  return false;
}

}  // namespace candela::trace
