// Uniform grid construction (see grid.h): resolution from the box's shape and the triangle
// count (cells ~ kGridDensity * N, per axis proportional to the extent), then two passes over
// the triangles' boxes (count, fill) into compressed rows.
#include "trace/accel/grid.h"

#include <algorithm>
#include <cmath>

namespace candela::trace {

namespace {
// Triangle boxes are widened by this fraction of a cell so that a hit on a cell boundary is
// found from either cell.
constexpr float kCellOverlap = 1e-3f;
}  // namespace

Grid build_grid(std::span<const Vec3> v) {
  Grid g;
  const size_t n = v.size() / 3;
  if (n == 0) return g;
  for (const Vec3& p : v) g.bounds.extend(p);
  Vec3 ext = g.bounds.diagonal();
  // Give flat boxes a thickness so every axis has cells of positive size.
  const float max_ext = std::max({ext.x, ext.y, ext.z, 1e-30f});
  for (int a = 0; a < 3; ++a) {
    const float pad = std::max(ext[a], max_ext * 1e-3f) * 1e-4f;
    g.bounds.lo[a] -= pad;
    g.bounds.hi[a] += pad;
  }
  ext = g.bounds.diagonal();
  const double volume = double(ext.x) * ext.y * ext.z;
  const double k = std::cbrt(kGridDensity * double(n) / volume);
  for (int a = 0; a < 3; ++a) {
    g.res[a] = std::clamp(static_cast<int>(std::ceil(ext[a] * k)), 1, kMaxGridRes);
    g.cell_size[a] = ext[a] / g.res[a];
    g.inv_cell_size[a] = 1.0f / g.cell_size[a];
  }
  const auto cell_range = [&](size_t t, int lo[3], int hi[3]) {
    Bounds3 b;
    b.extend(v[3 * t]);
    b.extend(v[3 * t + 1]);
    b.extend(v[3 * t + 2]);
    for (int a = 0; a < 3; ++a) {
      const float pad = kCellOverlap * g.cell_size[a];
      lo[a] = std::clamp(static_cast<int>((b.lo[a] - pad - g.bounds.lo[a]) * g.inv_cell_size[a]), 0,
                         g.res[a] - 1);
      hi[a] = std::clamp(static_cast<int>((b.hi[a] + pad - g.bounds.lo[a]) * g.inv_cell_size[a]), 0,
                         g.res[a] - 1);
    }
  };
  const auto index = [&](int x, int y, int z) { return (size_t(z) * g.res[1] + y) * g.res[0] + x; };
  g.cell_start.assign(g.cells() + 1, 0);
  int lo[3], hi[3];
  for (size_t t = 0; t < n; ++t) {
    cell_range(t, lo, hi);
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) ++g.cell_start[index(x, y, z) + 1];
  }
  for (size_t c = 0; c < g.cells(); ++c) g.cell_start[c + 1] += g.cell_start[c];
  g.items.resize(g.cell_start.back());
  std::vector<uint32_t> fill(g.cell_start.begin(), g.cell_start.end() - 1);
  for (size_t t = 0; t < n; ++t) {
    cell_range(t, lo, hi);
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x)
          g.items[fill[index(x, y, z)]++] = static_cast<uint32_t>(t);
  }
  return g;
}

}  // namespace candela::trace
