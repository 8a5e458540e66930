// Per-mesh acceleration (see mesh_accel.h): validation, build and the three query loops.
#include "trace/accel/mesh_accel.h"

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
    const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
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
  m.triangles.resize(kept.size());
  for (size_t i = 0; i < kept.size(); ++i) {
    const uint32_t t = kept[m.bvh.order[i]];
    m.triangles[i] = t;
    for (int k = 0; k < 3; ++k) m.vertices[3 * i + k] = mesh.positions[mesh.indices[3 * t + k]];
  }
  if (kind == AccelKind::Grid) {
    Stopwatch sw;
    m.grid = build_grid(m.vertices);
    m.build.ms = sw.milliseconds();
  }
  m.bvh.order = {};
  return m;
}

namespace {

// Tests triangles [first, first + count) of m, keeping the nearest (ties: smaller index).
inline bool test_range(const MeshAccel& m, const MeshRay& r, const uint32_t* ids, uint32_t first,
                       uint32_t count, MeshHit& hit) {
  bool found = false;
  const Vec3* v = m.vertices.data();
  // A tie at the current t is a hit only for a smaller triangle index; test just beyond it.
  float bound = std::nextafter(hit.tri.t, kInfinity);
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t i = ids ? ids[k] : first + k;
    TriangleHit h;
    if (!intersect_triangle(r.tri, v[3 * i], v[3 * i + 1], v[3 * i + 2], bound, h)) continue;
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

}  // namespace

bool intersect_mesh(const MeshAccel& m, const MeshRay& r, MeshHit& hit) {
  bool found = false;
  switch (m.kind) {
    case AccelKind::Bvh:
      traverse(m.bvh, r.box, hit.tri.t, [&](uint32_t first, uint32_t count) {
        found |= test_range(m, r, nullptr, first, count, hit);
        return false;
      });
      break;
    case AccelKind::Grid:
      walk_grid(m.grid, r.o, r.d, hit.tri.t, [&](const uint32_t* items, uint32_t count) {
        found |= test_range(m, r, items, 0, count, hit);
        return false;
      });
      break;
    case AccelKind::None:
      found = test_range(m, r, nullptr, 0, static_cast<uint32_t>(m.size()), hit);
      break;
  }
  return found;
}

bool occluded_mesh(const MeshAccel& m, const MeshRay& r, float t_max) {
  const Vec3* v = m.vertices.data();
  const auto any = [&](const uint32_t* ids, uint32_t first, uint32_t count) {
    for (uint32_t k = 0; k < count; ++k) {
      const uint32_t i = ids ? ids[k] : first + k;
      TriangleHit h;
      if (intersect_triangle(r.tri, v[3 * i], v[3 * i + 1], v[3 * i + 2], t_max, h)) return true;
    }
    return false;
  };
  bool hit = false;
  switch (m.kind) {
    case AccelKind::Bvh:
      traverse(m.bvh, r.box, t_max, [&](uint32_t first, uint32_t count) {
        return hit = any(nullptr, first, count);
      });
      break;
    case AccelKind::Grid:
      walk_grid(m.grid, r.o, r.d, t_max, [&](const uint32_t* items, uint32_t count) {
        return hit = any(items, 0, count);
      });
      break;
    case AccelKind::None:
      hit = any(nullptr, 0, static_cast<uint32_t>(m.size()));
      break;
  }
  return hit;
}

}  // namespace candela::trace
