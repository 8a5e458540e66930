// Built-in shapes: parameters in, an indexed Mesh in object space out (positions, unit normals,
// uvs, counter-clockwise front faces seen from outside). Parametric surfaces are sampled on a
// (u, v) grid whose seam column and pole rows repeat the first column's and the pole's position
// bit for bit, so welding vertices by position closes every surface exactly. Surfaces share
// vertices inside one smooth patch only; caps and sides get their own vertices so that the
// normals stay right at creases. compute_vertex_normals averages face normals weighted by area.
#include "scene/shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace candela::scene {
namespace {

// Angles of a closed ring of `segments` steps, with the last entry equal to the first, so that
// the seam vertex is exactly where the first one is. Angles run so that points
// (cos a, ., -sin a) go counter-clockwise seen from +y.
struct Ring {
  std::vector<float> cos_a, sin_a;
};
Ring make_ring(int segments) {
  Ring r;
  r.cos_a.resize(segments + 1);
  r.sin_a.resize(segments + 1);
  for (int s = 0; s < segments; ++s) {
    const double a = 2.0 * std::numbers::pi * s / segments;
    r.cos_a[s] = static_cast<float>(std::cos(a));
    r.sin_a[s] = static_cast<float>(std::sin(a));
  }
  r.cos_a[segments] = r.cos_a[0];
  r.sin_a[segments] = r.sin_a[0];
  return r;
}

void push_triangle(Mesh& m, uint32_t a, uint32_t b, uint32_t c) {
  m.indices.insert(m.indices.end(), {a, b, c});
}

// Quad a-b-c-d in counter-clockwise order as two triangles sharing the diagonal a-c.
void push_quad(Mesh& m, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  push_triangle(m, a, b, c);
  push_triangle(m, a, c, d);
}

uint32_t push_vertex(Mesh& m, Vec3 p, Vec3 n, Vec2 uv) {
  m.positions.push_back(p);
  m.normals.push_back(n);
  m.uvs.push_back(uv);
  return static_cast<uint32_t>(m.positions.size() - 1);
}

// A flat disc in y = y, facing +y (up) or -y, with its own vertices (normal along the axis).
void push_cap(Mesh& m, const Ring& ring, int segments, float radius, float y, bool up) {
  const Vec3 n{0, up ? 1.0f : -1.0f, 0};
  const uint32_t center = push_vertex(m, {0, y, 0}, n, {0.5f, 0.5f});
  const uint32_t first = static_cast<uint32_t>(m.positions.size());
  for (int s = 0; s < segments; ++s)
    push_vertex(m, {radius * ring.cos_a[s], y, -radius * ring.sin_a[s]}, n,
                {0.5f + 0.5f * ring.cos_a[s], 0.5f + 0.5f * ring.sin_a[s]});
  for (int s = 0; s < segments; ++s) {
    const uint32_t a = first + s, b = first + (s + 1) % segments;
    if (up)
      push_triangle(m, center, a, b);
    else
      push_triangle(m, center, b, a);
  }
}

int at_least(int v, int lo) {
  return std::max(v, lo);
}

}  // namespace

Mesh make_cube(float size) {
  Mesh m;
  m.name = "cube";
  const float h = size * 0.5f;
  // Corner i has x = bit 0, y = bit 1, z = bit 2 set to +h.
  for (int i = 0; i < 8; ++i) {
    const Vec3 p{(i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h};
    push_vertex(m, p, normalize(p), {(i & 1) ? 1.0f : 0.0f, (i & 2) ? 1.0f : 0.0f});
  }
  push_quad(m, 1, 3, 7, 5);  // +x
  push_quad(m, 0, 4, 6, 2);  // -x
  push_quad(m, 2, 6, 7, 3);  // +y
  push_quad(m, 0, 1, 5, 4);  // -y
  push_quad(m, 4, 5, 7, 6);  // +z
  push_quad(m, 0, 2, 3, 1);  // -z
  return m;
}

Mesh make_uv_sphere(float radius, int segments, int rings) {
  segments = at_least(segments, 3);
  rings = at_least(rings, 2);
  Mesh m;
  m.name = "sphere";
  const Ring ring = make_ring(segments);
  for (int r = 0; r <= rings; ++r) {
    const double phi = std::numbers::pi * r / rings;  // 0 at the north pole (+y)
    // The poles are exact so that all of a pole's copies weld to one point.
    const float sp = (r == 0 || r == rings) ? 0.0f : static_cast<float>(std::sin(phi));
    const float cp = r == 0 ? 1.0f : (r == rings ? -1.0f : static_cast<float>(std::cos(phi)));
    for (int s = 0; s <= segments; ++s) {
      const Vec3 n{sp * ring.cos_a[s], cp, -sp * ring.sin_a[s]};
      push_vertex(m, n * radius, n,
                  {static_cast<float>(s) / segments, 1.0f - static_cast<float>(r) / rings});
    }
  }
  const auto id = [&](int r, int s) { return static_cast<uint32_t>(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = id(r, s), b = id(r + 1, s), c = id(r + 1, s + 1), d = id(r, s + 1);
      // At the poles one triangle of the quad has zero area; leave it out.
      if (r != rings - 1) push_triangle(m, a, b, c);
      if (r != 0) push_triangle(m, a, c, d);
    }
  return m;
}

Mesh make_plane(float size_x, float size_z, int divisions) {
  divisions = at_least(divisions, 1);
  Mesh m;
  m.name = "plane";
  for (int i = 0; i <= divisions; ++i)
    for (int j = 0; j <= divisions; ++j) {
      const float u = static_cast<float>(i) / divisions, v = static_cast<float>(j) / divisions;
      push_vertex(m, {size_x * (u - 0.5f), 0, size_z * (v - 0.5f)}, {0, 1, 0}, {u, v});
    }
  const auto id = [&](int i, int j) { return static_cast<uint32_t>(i * (divisions + 1) + j); };
  for (int i = 0; i < divisions; ++i)
    for (int j = 0; j < divisions; ++j)
      push_quad(m, id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j));
  return m;
}

// The fan's rim vertices lie on the circle, so the fan is inscribed: it misses the slivers
// between chords and arc (a fraction 1 - sin(2 pi / n) n / (2 pi) of the area, 0.16% at 64).
Mesh make_disk(float radius, int segments) {
  segments = at_least(segments, 3);
  Mesh m;
  m.name = "disk";
  push_cap(m, make_ring(segments), segments, radius, 0, true);
  return m;
}

Mesh make_cylinder(float radius, float height, int segments) {
  segments = at_least(segments, 3);
  Mesh m;
  m.name = "cylinder";
  const Ring ring = make_ring(segments);
  const float h = height * 0.5f;
  for (int s = 0; s <= segments; ++s) {
    const Vec3 n{ring.cos_a[s], 0, -ring.sin_a[s]};
    const float u = static_cast<float>(s) / segments;
    push_vertex(m, {radius * n.x, h, radius * n.z}, n, {u, 1});
    push_vertex(m, {radius * n.x, -h, radius * n.z}, n, {u, 0});
  }
  for (int s = 0; s < segments; ++s) {
    const uint32_t top = 2 * s, bottom = 2 * s + 1;
    push_quad(m, top, bottom, bottom + 2, top + 2);
  }
  push_cap(m, ring, segments, radius, h, true);
  push_cap(m, ring, segments, radius, -h, false);
  return m;
}

Mesh make_cone(float radius, float height, int segments) {
  segments = at_least(segments, 3);
  Mesh m;
  m.name = "cone";
  const Ring ring = make_ring(segments);
  const float h = height * 0.5f;
  // The side's normal tilts up by the slope: perpendicular to (radius, -height) in the
  // meridian plane.
  const float len = std::hypot(radius, height);
  const float nr = len > 0 ? height / len : 1, ny = len > 0 ? radius / len : 0;
  for (int s = 0; s <= segments; ++s) {
    const Vec3 n{nr * ring.cos_a[s], ny, -nr * ring.sin_a[s]};
    push_vertex(m, {radius * ring.cos_a[s], -h, -radius * ring.sin_a[s]}, n,
                {static_cast<float>(s) / segments, 0});
  }
  // One apex vertex per segment, with the normal of the segment's middle, so the shading
  // around the tip does not average to straight up.
  for (int s = 0; s < segments; ++s) {
    const double a = 2.0 * std::numbers::pi * (s + 0.5) / segments;
    const Vec3 n{nr * static_cast<float>(std::cos(a)), ny, -nr * static_cast<float>(std::sin(a))};
    const uint32_t apex = push_vertex(m, {0, h, 0}, n, {(s + 0.5f) / segments, 1});
    push_triangle(m, apex, static_cast<uint32_t>(s), static_cast<uint32_t>(s + 1));
  }
  push_cap(m, ring, segments, radius, -h, false);
  return m;
}

Mesh make_torus(float major_radius, float minor_radius, int major_segments, int minor_segments) {
  major_segments = at_least(major_segments, 3);
  minor_segments = at_least(minor_segments, 3);
  Mesh m;
  m.name = "torus";
  const Ring major = make_ring(major_segments), minor = make_ring(minor_segments);
  for (int i = 0; i <= major_segments; ++i)
    for (int j = 0; j <= minor_segments; ++j) {
      const float ring_r = major_radius + minor_radius * minor.cos_a[j];
      const Vec3 n{minor.cos_a[j] * major.cos_a[i], minor.sin_a[j],
                   -minor.cos_a[j] * major.sin_a[i]};
      push_vertex(
          m, {ring_r * major.cos_a[i], minor_radius * minor.sin_a[j], -ring_r * major.sin_a[i]}, n,
          {static_cast<float>(i) / major_segments, static_cast<float>(j) / minor_segments});
    }
  const auto id = [&](int i, int j) { return static_cast<uint32_t>(i * (minor_segments + 1) + j); };
  for (int i = 0; i < major_segments; ++i)
    for (int j = 0; j < minor_segments; ++j)
      push_quad(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return m;
}

// Area weighting falls out of summing the unnormalised cross products (|e1 x e2| = 2 * area).
// Faces with an index out of range, a non-finite corner or zero area contribute nothing. A
// vertex whose faces cancel (a sheet folded onto itself) takes the unit normal of its first
// valid face; a vertex with no valid face at all (unused, or only on degenerate triangles that
// cover no pixel) gets (0, 1, 0). Every normal written is therefore unit length.
void compute_vertex_normals(Mesh& mesh) {
  const size_t n = mesh.positions.size();
  std::vector<Vec3> sum(n, Vec3{});
  std::vector<Vec3> first(n, Vec3{});
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    if (i0 >= n || i1 >= n || i2 >= n) continue;
    const Vec3 p0 = mesh.positions[i0];
    const Vec3 c = cross(mesh.positions[i1] - p0, mesh.positions[i2] - p0);
    const float len = length(c);
    if (!std::isfinite(len) || len == 0) continue;
    for (uint32_t i : {i0, i1, i2}) {
      sum[i] += c;
      if (first[i] == Vec3{}) first[i] = c / len;
    }
  }
  mesh.normals.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const float len = length(sum[i]);
    if (std::isfinite(len) && len > 0)
      mesh.normals[i] = sum[i] / len;
    else if (first[i] != Vec3{})
      mesh.normals[i] = first[i];
    else
      mesh.normals[i] = {0, 1, 0};
  }
}

}  // namespace candela::scene
