// Uniform patch subdivision with per-surface vertex welding (see radiosity_patches.h).
#include "light/radiosity_patches.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

namespace candela::light {

namespace {

// Welds vertices of one surface: equal within `tol` in position and with normals within ~8°.
struct Welder {
  float tol;
  std::unordered_map<uint64_t, std::vector<uint32_t>> cells;
  PatchSurface* s;

  static uint64_t key(int64_t x, int64_t y, int64_t z) {
    const auto h = [](int64_t v) { return uint64_t(v) * 0x9E3779B97F4A7C15ull; };
    return h(x) ^ (h(y) >> 1) ^ (h(z) << 1) ^ uint64_t(z);
  }
  uint32_t add(Vec3 p, Vec3 n) {
    const int64_t cx = int64_t(std::floor(p.x / tol)), cy = int64_t(std::floor(p.y / tol)),
                  cz = int64_t(std::floor(p.z / tol));
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells.end()) continue;
          for (uint32_t v : it->second) {
            const Vec3 d = s->positions[v] - p;
            if (dot(d, d) <= tol * tol && dot(s->normals[v], n) > 0.99f) return v;
          }
        }
    const uint32_t v = uint32_t(s->positions.size());
    s->positions.push_back(p);
    s->normals.push_back(n);
    cells[key(cx, cy, cz)].push_back(v);
    return v;
  }
};

Color clamp_albedo(Color c) {
  for (int i = 0; i < 3; ++i) c[i] = std::clamp(std::isfinite(c[i]) ? c[i] : 0.0f, 0.0f, 0.999f);
  return c;
}

}  // namespace

Result<PatchMesh> subdivide_patches(const scene::Scene& scene, float max_area) {
  if (!(max_area > 0) || !std::isfinite(max_area))
    return Error{
        "", 0,
        "radiosity: the maximum patch area must be positive, got " + std::to_string(max_area)};
  const scene::FlattenResult flat = scene::flatten(scene);
  // Welding tolerance: a millionth of the scene's extent.
  Bounds3 world;
  for (const scene::Instance& in : flat.instances)
    for (const Vec3& p : scene.meshes[in.mesh].positions)
      world.extend(transform_point(in.world_from_object, p));
  const Vec3 ext = !world.empty() ? world.diagonal() : Vec3{1, 1, 1};
  const float tol = std::max(1e-6f * std::max({ext.x, ext.y, ext.z}), 1e-9f);

  PatchMesh out;
  out.max_patch_area = max_area;
  for (const scene::Instance& in : flat.instances) {
    const scene::Mesh& mesh = scene.meshes[in.mesh];
    const scene::Material& mat =
        scene.materials[in.material < scene.materials.size() ? in.material : 0];
    PatchSurface surf;
    surf.node = in.node;
    surf.first_patch = uint32_t(out.patches.size());
    Welder weld{tol, {}, &surf};
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      const uint32_t* ix = &mesh.indices[3 * t];
      if (ix[0] >= mesh.vertex_count() || ix[1] >= mesh.vertex_count() ||
          ix[2] >= mesh.vertex_count())
        continue;
      const Vec3 a = transform_point(in.world_from_object, mesh.positions[ix[0]]);
      const Vec3 b = transform_point(in.world_from_object, mesh.positions[ix[1]]);
      const Vec3 c = transform_point(in.world_from_object, mesh.positions[ix[2]]);
      const Vec3 nc = cross(b - a, c - a);
      const float area = 0.5f * length(nc);
      if (!(area > 0) || !std::isfinite(area)) continue;
      const Vec3 n = nc / (2 * area);
      const int k = std::max(1, int(std::ceil(std::sqrt(double(area) / max_area) - 1e-6)));
      if (out.patches.size() + size_t(k) * k > kMaxPatches)
        return Error{
            "", 0,
            "radiosity: more than " + std::to_string(kMaxPatches) + " patches; raise --patch-area"};
      // Grid vertices P(i, j) = a + (b - a) i/k + (c - a) j/k, i + j <= k.
      std::vector<uint32_t> grid;
      grid.reserve(size_t(k + 1) * (k + 2) / 2);
      const auto at = [&](int i, int j) { return grid[size_t(i) * (2 * k + 3 - i) / 2 + j]; };
      for (int i = 0; i <= k; ++i)
        for (int j = 0; j <= k - i; ++j)
          grid.push_back(weld.add(a + (b - a) * (float(i) / k) + (c - a) * (float(j) / k), n));
      const auto emit = [&](uint32_t v0, uint32_t v1, uint32_t v2) {
        Patch p;
        p.v[0] = v0, p.v[1] = v1, p.v[2] = v2;
        for (int e = 0; e < 3; ++e) p.p[e] = surf.positions[p.v[e]];
        p.centre = (p.p[0] + p.p[1] + p.p[2]) / 3.0f;
        p.normal = n;
        p.area = area / float(k * k);
        p.reflectance = clamp_albedo(mat.color);
        p.emission = mat.emissive;
        p.surface = uint32_t(out.surfaces.size());
        surf.indices.insert(surf.indices.end(), {v0, v1, v2});
        out.total_area += p.area;
        out.patches.push_back(p);
      };
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k - i; ++j) {
          emit(at(i, j), at(i + 1, j), at(i, j + 1));
          if (i + j + 1 < k) emit(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
    if (!surf.indices.empty()) out.surfaces.push_back(std::move(surf));
  }
  return out;
}

}  // namespace candela::light
