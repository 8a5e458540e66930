// The reference hemicube by five full raster::render calls (see hemicube_reference.h).
#include "light/hemicube_reference.h"

#include <cmath>

#include "raster/framebuffer.h"
#include "raster/pipeline.h"

namespace candela::test {

scene::Scene make_hemicube_scene(const light::PatchMesh& pm) {
  scene::Scene s;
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
  for (size_t k = 0; k < pm.patches.size(); ++k) {
    const Color id = encode_patch_id(uint32_t(k));
    for (const Vec3& v : pm.patches[k].p) {
      mesh.indices.push_back(uint32_t(mesh.positions.size()));
      mesh.positions.push_back(v);
      mesh.colors.push_back(id);
    }
  }
  s.meshes.push_back(std::move(mesh));
  scene::Node node;
  node.mesh = 0;
  node.material = 0;
  s.nodes.push_back(node);
  s.roots.push_back(0);
  return s;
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

Result<double> hemicube_form_factors_full_render(scene::Scene& s, const light::PatchMesh& pm,
                                                 uint32_t shooter, const light::Hemicube& cube,
                                                 int threads, std::vector<float>& F) {
  F.assign(pm.patches.size(), 0.0f);
  const light::Patch& sp = pm.patches[shooter];
  const Vec3 n = sp.normal;
  const Vec3 helper = std::fabs(n.x) < 0.6f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalize(cross(helper, n)), v = cross(n, u);
  const Vec3 eye = sp.centre + n * (0.5f * cube.depth.near);
  const struct {
    Vec3 dir, up;
    bool top;
  } faces[5] = {{n, u, true}, {u, n, false}, {-u, n, false}, {v, n, false}, {-v, n, false}};
  raster::RasterSettings rs;
  rs.threads = threads;
  rs.cull = raster::CullMode::None;
  rs.shading = scene::ShadingMode::Unlit;
  const int res = cube.res;
  auto fb = raster::make_framebuffer(res, res);
  if (!fb) return fb.error();
  const scene::Camera saved = s.camera;
  std::vector<uint32_t> seen;
  for (const auto& f : faces) {
    scene::Camera& c = s.camera;
    c.projection = scene::Projection::Perspective;
    c.opencv.reset();
    c.eye = eye;
    c.target = eye + f.dir;
    c.up = f.up;
    c.fov_y_deg = 90;
    c.near = cube.depth.near;
    c.far = cube.depth.far;
    auto r = raster::render(s, rs, *fb);
    if (!r) {
      s.camera = saved;
      return r.error();
    }
    for (int y = f.top ? 0 : res / 2; y < res; ++y)
      for (int x = 0; x < res; ++x) {
        const size_t px = fb->index(x, y);
        const uint32_t id = decode_patch_id(fb->r[px], fb->g[px]);
        if (id == 0 || id > F.size()) continue;
        if (F[id - 1] == 0) seen.push_back(id - 1);
        F[id - 1] +=
            f.top ? cube.top[size_t(y) * res + x] : cube.side[size_t(y - res / 2) * res + x];
      }
  }
  s.camera = saved;
  double sum = 0;
  for (uint32_t j : seen) {
    const light::Patch& pj = pm.patches[j];
    if (j == shooter || dot(pj.normal, sp.centre - pj.centre) <= 0) {
      F[j] = 0;
      continue;
    }
    sum += F[j];
  }
  return sum;
}

}  // namespace candela::test
