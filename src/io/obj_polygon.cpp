// OBJ polygon triangulation (see obj_polygon.h).
#include "io/obj_polygon.h"

#include <cmath>
#include <numbers>

#include "scene/tessellate.h"

namespace candela::io::obj_detail {
namespace {

struct P3 {
  double x, y, z;
};

P3 position(const std::vector<tinyobj::real_t>& v, const tinyobj::index_t& c) {
  const size_t k = static_cast<size_t>(c.vertex_index) * 3;
  return {v[k], v[k + 1], v[k + 2]};
}

void fan(const tinyobj::index_t* c, size_t count, std::vector<tinyobj::index_t>& out) {
  for (size_t k = 1; k + 1 < count; ++k) out.insert(out.end(), {c[0], c[k], c[k + 1]});
}

// Whether some corners are not on one line.
bool spans_area(const std::vector<tinyobj::real_t>& positions, const tinyobj::index_t* c,
                size_t count) {
  const P3 o = position(positions, c[0]);
  for (size_t k = 1; k + 1 < count; ++k) {
    const P3 a = position(positions, c[k]), b = position(positions, c[k + 1]);
    const P3 d{a.x - o.x, a.y - o.y, a.z - o.z}, e{b.x - o.x, b.y - o.y, b.z - o.z};
    if (d.y * e.z - d.z * e.y != 0 || d.z * e.x - d.x * e.z != 0 || d.x * e.y - d.y * e.x != 0)
      return true;
  }
  return false;
}

// Strictly convex and turning once: every turn left and the turning angles summing to one
// full turn (a pentagram turns left everywhere, twice around).
bool strictly_convex(const std::vector<scene::Vec2d>& p) {
  const size_t n = p.size();
  double turning = 0;
  for (size_t k = 0; k < n; ++k) {
    const scene::Vec2d a = p[(k + 1) % n] - p[k], b = p[(k + 2) % n] - p[(k + 1) % n];
    const double c = scene::cross(a, b);
    if (!(c > 0)) return false;
    turning += std::atan2(c, scene::dot(a, b));
  }
  return turning < 3 * std::numbers::pi;  // 2 pi up to rounding; a double turn is 4 pi
}

}  // namespace

PolygonResult triangulate_polygon(const std::vector<tinyobj::real_t>& positions,
                                  const tinyobj::index_t* c, size_t count,
                                  std::vector<tinyobj::index_t>& out) {
  if (count == 3) {
    out.insert(out.end(), {c[0], c[1], c[2]});
    return PolygonResult::Fanned;
  }
  // Newell's normal: the plane's normal for a planar face, the best fit for a warped one.
  P3 n{0, 0, 0};
  for (size_t k = 0; k < count; ++k) {
    const P3 a = position(positions, c[k]), b = position(positions, c[(k + 1) % count]);
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  if (!std::isfinite(len) || (len == 0 && !spans_area(positions, c, count))) {
    fan(c, count, out);
    return PolygonResult::Fanned;
  }
  // A face with extent whose normal cancels: lobes of opposite sense (a symmetric bow-tie).
  if (len == 0) return PolygonResult::SelfIntersecting;
  n = {n.x / len, n.y / len, n.z / len};
  // A basis (u, v) of the plane with u x v = n, so the face runs counter-clockwise in (u, v).
  const P3 axis = std::fabs(n.x) <= std::fabs(n.y) && std::fabs(n.x) <= std::fabs(n.z)
                      ? P3{1, 0, 0}
                      : (std::fabs(n.y) <= std::fabs(n.z) ? P3{0, 1, 0} : P3{0, 0, 1});
  P3 u{n.y * axis.z - n.z * axis.y, n.z * axis.x - n.x * axis.z, n.x * axis.y - n.y * axis.x};
  const double ul = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
  u = {u.x / ul, u.y / ul, u.z / ul};
  const P3 v{n.y * u.z - n.z * u.y, n.z * u.x - n.x * u.z, n.x * u.y - n.y * u.x};
  std::vector<std::vector<scene::Vec2d>> ring(1);
  ring[0].reserve(count);
  for (size_t k = 0; k < count; ++k) {
    const P3 p = position(positions, c[k]);
    ring[0].push_back({p.x * u.x + p.y * u.y + p.z * u.z, p.x * v.x + p.y * v.y + p.z * v.z});
  }
  if (strictly_convex(ring[0])) {
    fan(c, count, out);
    return PolygonResult::Fanned;
  }
  auto t = scene::tessellate(ring, scene::FillRule::NonZero);
  if (!t) return PolygonResult::SelfIntersecting;
  for (const auto& tri : t->triangles)
    for (uint32_t k : tri)
      if (t->source[k] < 0) return PolygonResult::SelfIntersecting;
  for (const auto& tri : t->triangles)
    for (uint32_t k : tri) out.push_back(c[t->source[k]]);
  return PolygonResult::Tessellated;
}

}  // namespace candela::io::obj_detail
