// A uniform grid over a mesh's triangles (Fujimoto, Tanaka and Iwata 1986), walked with the
// 3D-DDA of Amanatides and Woo 1987 ("A fast voxel traversal algorithm"). In: triangle
// vertices, three per triangle. Out: cells of about kGridDensity triangles on average (at most
// kMaxGridRes per axis), each listing every triangle whose (slightly widened) box overlaps it.
// The walk visits cells front to back and stops once the best hit lies before the next cell, so
// it returns the same nearest hit as a BVH or brute force.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "core/bounds.h"
#include "trace/ray.h"

namespace candela::trace {

constexpr float kGridDensity = 3.0f;  // cells per triangle (Ize et al. 2006 suggest 2 to 5)
constexpr int kMaxGridRes = 256;

struct Grid {
  Bounds3 bounds;
  int res[3] = {0, 0, 0};
  Vec3 cell_size, inv_cell_size;
  std::vector<uint32_t> cell_start;  // res^3 + 1 offsets into items (CSR)
  std::vector<uint32_t> items;       // triangle indices
  size_t cells() const { return size_t(res[0]) * res[1] * res[2]; }
};

Grid build_grid(std::span<const Vec3> triangle_vertices);

// Calls visit(items, count) for each cell the ray crosses for t in (0, t_max], front to back;
// visit may lower t_max and returns true to stop. The walk ends once t_max lies before the next
// cell (widened by a relative kGridStopSlack so rounding in the DDA never skips a closer hit).
constexpr float kGridStopSlack = 1e-4f;

template <class Visit>
void walk_grid(const Grid& g, Vec3 o, Vec3 d, const float& t_max, Visit&& visit) {
  if (g.cells() == 0) return;
  float t0 = 0, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    const float inv = 1.0f / d[a];
    float tn = (g.bounds.lo[a] - o[a]) * inv, tf = (g.bounds.hi[a] - o[a]) * inv;
    if (tn > tf) std::swap(tn, tf);
    tf *= 1 + 2 * gamma(3);
    t0 = tn > t0 ? tn : t0;
    t1 = tf < t1 ? tf : t1;
  }
  if (!(t0 <= t1)) return;
  const Vec3 p = o + d * t0;
  int cell[3], step[3], end[3];
  float t_next[3], t_delta[3];
  for (int a = 0; a < 3; ++a) {
    int c = static_cast<int>((p[a] - g.bounds.lo[a]) * g.inv_cell_size[a]);
    c = c < 0 ? 0 : (c >= g.res[a] ? g.res[a] - 1 : c);
    cell[a] = c;
    if (d[a] > 0) {
      step[a] = 1, end[a] = g.res[a];
      t_next[a] = (g.bounds.lo[a] + (c + 1) * g.cell_size[a] - o[a]) / d[a];
      t_delta[a] = g.cell_size[a] / d[a];
    } else if (d[a] < 0) {
      step[a] = -1, end[a] = -1;
      t_next[a] = (g.bounds.lo[a] + c * g.cell_size[a] - o[a]) / d[a];
      t_delta[a] = -g.cell_size[a] / d[a];
    } else {
      step[a] = 0, end[a] = -1;
      t_next[a] = kInfinity;
      t_delta[a] = kInfinity;
    }
  }
  for (;;) {
    const size_t idx = (size_t(cell[2]) * g.res[1] + cell[1]) * g.res[0] + cell[0];
    const uint32_t b = g.cell_start[idx], e = g.cell_start[idx + 1];
    if (e > b && visit(g.items.data() + b, e - b)) return;
    const int a =
        t_next[0] < t_next[1] ? (t_next[0] < t_next[2] ? 0 : 2) : (t_next[1] < t_next[2] ? 1 : 2);
    const float t_exit = t_next[a];
    if (t_max < t_exit * (1 - kGridStopSlack) || t_exit > t1) return;
    cell[a] += step[a];
    if (cell[a] == end[a]) return;
    t_next[a] += t_delta[a];
  }
}

}  // namespace candela::trace
