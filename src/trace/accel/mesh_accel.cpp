// Per-mesh acceleration (see mesh_accel.h): validation, build and the three query loops.
// Nearest hit walks the 32-byte nodes (bvh.h: near child first by the split axis sign, which
// measured faster for coherent camera rays). Any hit walks the 4-wide nodes with a fixed stack:
// the four children are slab-tested at once, leaf children are intersected on the spot, four
// triangles at a time from their packed blocks (the walk ends at the first hit), and of several
// interior children the nearest is taken next and the rest are stacked unsorted (an any-hit walk
// needs no order, only a good first guess).
#include "trace/accel/mesh_accel.h"

#include <bit>

#include "core/timer.h"

namespace candela::trace {

MeshAccel build_mesh_accel(const scene::Mesh& mesh, AccelKind kind, parallel::Executor& executor) {
  MeshAccel m;
  m.kind = kind;
  const size_t n = mesh.triangle_count(), nv = mesh.positions.size();
  std::vector<Bounds3> boxes;
  boxes.reserve(n);
  std::vector<uint32_t> kept;
  kept.reserve(n);
  for (size_t t = 0; t < n; ++t) {
    const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1],
                   i2 = mesh.indices[3 * t + 2];
    if (i0 >= nv || i1 >= nv || i2 >= nv) {
      ++m.dropped_invalid;
      continue;
    }
    const Vec3 p0 = mesh.positions[i0], p1 = mesh.positions[i1], p2 = mesh.positions[i2];
    if (!is_finite(p0) || !is_finite(p1) || !is_finite(p2)) {
      ++m.dropped_invalid;
      continue;
    }
    const Vec3 c = cross(p1 - p0, p2 - p0);
    if (!(dot(c, c) > 0)) {  // zero (or underflowing) area: no ray can hit it
      ++m.dropped_degenerate;
      continue;
    }
    Bounds3 b;
    b.extend(p0), b.extend(p1), b.extend(p2);
    boxes.push_back(b);
    kept.push_back(static_cast<uint32_t>(t));
    m.bounds.lo = min(m.bounds.lo, b.lo);
    m.bounds.hi = max(m.bounds.hi, b.hi);
  }
  if (kind == AccelKind::Bvh) {
    m.bvh = build_bvh(boxes, executor, &m.build);
  } else {
    m.bvh.order.resize(kept.size());
    for (uint32_t i = 0; i < kept.size(); ++i) m.bvh.order[i] = i;
  }
  m.vertices.resize(3 * kept.size());
  m.coords.resize(9 * kept.size());
  m.triangles.resize(kept.size());
  for (size_t i = 0; i < kept.size(); ++i) {
    const uint32_t t = kept[m.bvh.order[i]];
    m.triangles[i] = t;
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = mesh.positions[mesh.indices[3 * t + k]];
      m.vertices[3 * i + k] = p;
      m.coords[9 * i + 3 * k] = p.x, m.coords[9 * i + 3 * k + 1] = p.y,
                           m.coords[9 * i + 3 * k + 2] = p.z;
    }
  }
  if (kind == AccelKind::Bvh) m.wide = make_wide_bvh(m.bvh, m.coords);
  if (kind == AccelKind::Grid) {
    Stopwatch sw;
    m.grid = build_grid(m.vertices);
    m.build.ms = sw.milliseconds();
  }
  m.bvh.order = {};
  return m;
}

namespace {

// Tests triangles [first, first + count) of m (or those listed in ids), keeping the nearest
// (ties: smaller index).
[[gnu::always_inline]] inline bool test_range(const MeshAccel& m, const TriangleRay& r,
                                              const uint32_t* ids, uint32_t first, uint32_t count,
                                              MeshHit& hit) {
  bool found = false;
  const float* p = m.coords.data();
  // A tie at the current t is a hit only for a smaller triangle index; test just beyond it.
  float bound = std::nextafter(hit.tri.t, kInfinity);
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t i = ids ? ids[k] : first + k;
    TriangleHit h;
    if (!intersect_triangle(r, p + 9 * size_t(i), bound, h)) continue;
    if (h.t < hit.tri.t || m.triangles[i] < hit.triangle) {
      hit.tri = h;
      hit.triangle = m.triangles[i];
      hit.slot = i;
      bound = std::nextafter(h.t, kInfinity);
      found = true;
    }
  }
  return found;
}

[[gnu::always_inline]] inline bool any_in_range(const MeshAccel& m, const TriangleRay& r,
                                                const uint32_t* ids, uint32_t first, uint32_t count,
                                                float t_max) {
  const float* p = m.coords.data();
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t i = ids ? ids[k] : first + k;
    TriangleHit h;
    if (intersect_triangle(r, p + 9 * size_t(i), t_max, h)) return true;
  }
  return false;
}

bool any_in_bvh(const MeshAccel& m, const MeshRay& r, float t_max) {
  const WideBvh& bvh = m.wide;
  if (bvh.nodes.empty()) return any_in_range(m, r.tri, nullptr, 0, bvh.root_count, t_max);
  const WideNode* nodes = bvh.nodes.data();
  const WideRay wr = make_wide_ray(r.node);
  // Each wide node on the path leaves at most three children behind.
  uint32_t stack[(kWideBvhWidth - 1) * kMaxBvhDepth];
  int sp = 0;
  uint32_t i = 0;
  for (;;) {
    const WideNode& n = nodes[i];
    __m128 tn;
    const unsigned mask = hit_wide(n, wr, t_max, tn);
    for (unsigned l = mask & n.leaves; l != 0; l &= l - 1) {
      const int c = std::countr_zero(l);
      const Triangle4* q = bvh.triangles.data() + n.child[c];
      for (uint32_t b = 0; b < triangle4_blocks(n.count[c]); ++b)
        if (intersect_triangle4(r.tri, q[b], t_max) != 0) return true;
    }
    const unsigned inner = mask & ~n.leaves;
    if (inner == 0) {
      if (sp == 0) return false;
      i = stack[--sp];
    } else if ((inner & (inner - 1)) == 0) {
      i = n.child[std::countr_zero(inner)];
    } else {
      alignas(16) float t[kWideBvhWidth];
      _mm_store_ps(t, tn);
      int near = std::countr_zero(inner);
      for (unsigned k = inner & (inner - 1); k != 0; k &= k - 1)
        if (t[std::countr_zero(k)] < t[near]) near = std::countr_zero(k);
      for (unsigned k = inner & ~(1u << near); k != 0; k &= k - 1)
        stack[sp++] = n.child[std::countr_zero(k)];
      i = n.child[near];
    }
  }
}

}  // namespace

bool intersect_mesh(const MeshAccel& m, const MeshRay& r, MeshHit& hit) {
  switch (m.kind) {
    case AccelKind::Bvh: {
      bool found = false;
      traverse(m.bvh, r.node, hit.tri.t, [&](uint32_t first, uint32_t count) {
        found |= test_range(m, r.tri, nullptr, first, count, hit);
        return false;
      });
      return found;
    }
    case AccelKind::Grid: {
      bool found = false;
      walk_grid(m.grid, r.o, r.d, hit.tri.t, [&](const uint32_t* items, uint32_t count) {
        found |= test_range(m, r.tri, items, 0, count, hit);
        return false;
      });
      return found;
    }
    case AccelKind::None:
      return test_range(m, r.tri, nullptr, 0, static_cast<uint32_t>(m.size()), hit);
  }
  return false;
}

bool occluded_mesh(const MeshAccel& m, const MeshRay& r, float t_max) {
  switch (m.kind) {
    case AccelKind::Bvh:
      return any_in_bvh(m, r, t_max);
    case AccelKind::Grid: {
      bool hit = false;
      walk_grid(m.grid, r.o, r.d, t_max, [&](const uint32_t* items, uint32_t count) {
        return hit = any_in_range(m, r.tri, items, 0, count, t_max);
      });
      return hit;
    }
    case AccelKind::None:
      return any_in_range(m, r.tri, nullptr, 0, static_cast<uint32_t>(m.size()), t_max);
  }
  return false;
}

}  // namespace candela::trace
