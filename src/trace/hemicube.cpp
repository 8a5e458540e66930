// Hemicube form factors drawn by the rasterizer (see hemicube.h).
#include "trace/hemicube.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "raster/pipeline.h"

namespace candela::trace {

HemicubeScene make_hemicube_scene(const PatchMesh& pm) {
  HemicubeScene hs;
  scene::Scene& s = hs.scene;
  s.image.background = {0, 0, 0};
  s.ambient_light = {0, 0, 0};
  scene::Material m;
  m.color = {1, 1, 1};
  m.shading = scene::ShadingMode::Unlit;
  m.two_sided = true;
  s.materials.push_back(m);
  scene::Mesh mesh;
  mesh.positions.reserve(3 * pm.patches.size());
  mesh.colors.reserve(3 * pm.patches.size());
  Bounds3 b;
  for (size_t k = 0; k < pm.patches.size(); ++k) {
    const Color id = encode_patch_id(uint32_t(k));
    for (const Vec3& v : pm.patches[k].p) {
      mesh.indices.push_back(uint32_t(mesh.positions.size()));
      mesh.positions.push_back(v);
      mesh.colors.push_back(id);
      b.extend(v);
    }
  }
  s.meshes.push_back(std::move(mesh));
  scene::Node node;
  node.mesh = 0;
  node.material = 0;
  s.nodes.push_back(node);
  s.roots.push_back(0);
  const float diag = b.empty() ? 1.0f : std::max(length(b.diagonal()), 1e-6f);
  hs.near = 1e-3f * diag;
  hs.far = 2.0f * diag;
  return hs;
}

Color encode_patch_id(uint32_t k) {
  const uint32_t id = k + 1;  // 0 is the background
  return {float(id & 0xFFFu), float(id >> 12), 0};
}

uint32_t decode_patch_id(float r, float g) {
  const float rr = std::round(r), gg = std::round(g);
  if (!(std::fabs(r - rr) < 0.25f && std::fabs(g - gg) < 0.25f) || rr < 0 || gg < 0) return 0;
  return uint32_t(rr) + (uint32_t(gg) << 12);
}

Result<Hemicube> make_hemicube(int res, int threads) {
  if (res < 2 || res % 2 || res > 4096)
    return Error{"", 0, "radiosity: the hemicube resolution must be even, in [2, 4096], got " + std::to_string(res)};
  auto fb = raster::make_framebuffer(res, res);
  if (!fb) return fb.error();
  Hemicube h;
  h.res = res;
  h.threads = threads;
  h.fb = std::move(fb).value();
  h.top.assign(size_t(res) * res, 0);
  h.side.assign(size_t(res) * res, 0);
  const double da = 4.0 / (double(res) * res), pi = std::numbers::pi;
  double sum = 0;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      const double u = (x + 0.5) * 2 / res - 1, v = (y + 0.5) * 2 / res - 1;
      const double r = u * u + v * v + 1;
      h.top[size_t(y) * res + x] = float(da / (pi * r * r));
      sum += da / (pi * r * r);
      if (v > 0) {
        h.side[size_t(y) * res + x] = float(v * da / (pi * r * r));
        sum += 4 * v * da / (pi * r * r);
      }
    }
  for (float& f : h.top) f = float(f / sum);
  for (float& f : h.side) f = float(f / sum);
  return h;
}

Result<double> hemicube_form_factors(HemicubeScene& hs, const PatchMesh& pm, uint32_t shooter, Hemicube& cube,
                                     std::vector<float>& F) {
  F.assign(pm.patches.size(), 0.0f);
  const Patch& sp = pm.patches[shooter];
  const Vec3 n = sp.normal;
  // A tangent frame (u, v, n); the faces' roll does not matter, the weights are symmetric.
  const Vec3 helper = std::fabs(n.x) < 0.6f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalize(cross(helper, n)), v = cross(n, u);
  const Vec3 eye = sp.centre + n * (0.5f * hs.near);
  const struct {
    Vec3 dir, up;
    bool top;
  } faces[5] = {{n, u, true}, {u, n, false}, {-u, n, false}, {v, n, false}, {-v, n, false}};
  raster::RasterSettings rs;
  rs.threads = cube.threads;
  rs.cull = raster::CullMode::None;
  rs.shading = scene::ShadingMode::Unlit;
  // Only the camera changes from face to face; it is restored afterwards.
  scene::Scene& s = hs.scene;
  const scene::Camera saved = s.camera;
  std::vector<uint32_t> seen;
  const int res = cube.res;
  for (const auto& f : faces) {
    scene::Camera& c = s.camera;
    c.projection = scene::Projection::Perspective;
    c.opencv.reset();
    c.eye = eye;
    c.target = eye + f.dir;
    c.up = f.up;
    c.fov_y_deg = 90;
    c.near = hs.near;
    c.far = hs.far;
    auto r = raster::render(s, rs, cube.fb, &cube.memory);
    if (!r) {
      s.camera = saved;
      return r.error();
    }
    ++cube.renders;
    const std::vector<float>& w = f.top ? cube.top : cube.side;
    for (int y = f.top ? 0 : res / 2; y < res; ++y)
      for (int x = 0; x < res; ++x) {
        const size_t px = cube.fb.index(x, y);
        const uint32_t id = decode_patch_id(cube.fb.r[px], cube.fb.g[px]);
        if (id == 0 || id > F.size()) continue;
        if (F[id - 1] == 0) seen.push_back(id - 1);
        F[id - 1] += w[size_t(y) * res + x];
      }
  }
  s.camera = saved;
  double sum = 0;
  for (uint32_t j : seen) {
    const Patch& pj = pm.patches[j];
    if (j == shooter || dot(pj.normal, sp.centre - pj.centre) <= 0) {
      F[j] = 0;  // the back of a one-sided surface receives nothing
      continue;
    }
    sum += F[j];
  }
  return sum;
}

}  // namespace candela::trace
