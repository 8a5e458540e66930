// Progressive-refinement radiosity and its Gouraud display (see radiosity.h).
#include "light/radiosity.h"

#include <algorithm>
#include <cmath>

#include "core/timer.h"
#include "light/hemicube.h"
#include "light/radiosity_patches.h"
#include "raster/pipeline.h"

namespace candela::light {

namespace {

double luminance(Color c) {
  return (double(c.x) + c.y + c.z) / 3;
}

// Area-weighted mean of the patch radiances around each welded vertex.
RadiositySolution to_vertices(const PatchMesh& pm, const std::vector<Color>& shown) {
  RadiositySolution sol;
  for (const PatchSurface& s : pm.surfaces) {
    scene::Mesh m;
    m.name = "radiosity";
    m.positions = s.positions;
    m.normals = s.normals;
    m.indices = s.indices;
    std::vector<Color> sum(s.positions.size());
    std::vector<float> w(s.positions.size(), 0);
    const size_t n = s.indices.size() / 3;
    for (size_t t = 0; t < n; ++t) {
      const Patch& p = pm.patches[s.first_patch + t];
      for (uint32_t v : p.v) sum[v] += shown[s.first_patch + t] * p.area, w[v] += p.area;
    }
    m.colors.resize(sum.size());
    for (size_t v = 0; v < sum.size(); ++v) m.colors[v] = w[v] > 0 ? sum[v] / w[v] : Color{};
    sol.surfaces.push_back(std::move(m));
  }
  return sol;
}

}  // namespace

Result<RadiositySolution> solve_radiosity(const scene::Scene& scene, const RadiositySettings& st,
                                          RadiosityStats* stats_out,
                                          RadiosityPatchResult* patches_out) {
  RadiosityStats stats;
  Stopwatch sw;
  auto sub = subdivide_patches(scene, st.max_patch_area);
  if (!sub) return sub.error();
  const PatchMesh& pm = *sub;
  auto cube = make_hemicube(st.hemicube_res, st.threads, pm);
  if (!cube) return cube.error();
  stats.ms_subdivide = sw.milliseconds();
  stats.patches = pm.patches.size();
  stats.surfaces = pm.surfaces.size();
  for (const PatchSurface& s : pm.surfaces) stats.vertices += s.positions.size();

  Stopwatch solve;
  const size_t n = pm.patches.size();
  std::vector<Color> B(n), dB(n);
  for (size_t i = 0; i < n; ++i) {
    B[i] = dB[i] = pm.patches[i].emission;
    stats.emitted_power += luminance(pm.patches[i].emission) * pm.patches[i].area;
  }
  const size_t max_shots = st.max_shots ? st.max_shots : 50 * n;
  std::vector<float> F;
  double unshot = stats.emitted_power;
  Stopwatch shoot_clock;
  while (n > 0 && stats.shots < max_shots) {
    shoot_clock = Stopwatch{};
    size_t best = 0;
    double best_power = -1;
    unshot = 0;
    for (size_t i = 0; i < n; ++i) {
      const double p = luminance(dB[i]) * pm.patches[i].area;
      unshot += p;
      if (p > best_power) best_power = p, best = i;
    }
    if (!(unshot > st.threshold * stats.emitted_power) || best_power <= 0) break;
    // Done: the shot budget, or the unshot power's way from all of the emission down to the
    // threshold on a log scale (it falls about geometrically with the shots).
    const double towards = std::log(unshot / stats.emitted_power) / std::log(double(st.threshold));
    if (!report(st.progress,
                std::clamp(std::max(double(stats.shots) / double(max_shots), towards), 0.0, 1.0),
                "radiosity"))
      return Error{"", 0, "cancelled"};
    stats.ms_shoot += shoot_clock.milliseconds();
    Stopwatch ff_clock;
    hemicube_form_factors(pm, uint32_t(best), *cube, F);
    stats.ms_form_factors += ff_clock.milliseconds();
    shoot_clock = Stopwatch{};
    const Color shoot = dB[best];
    const float ai = pm.patches[best].area;
    dB[best] = {};
    for (size_t j = 0; j < n; ++j) {
      if (F[j] <= 0) continue;
      const Color d = pm.patches[j].reflectance * shoot * (F[j] * ai / pm.patches[j].area);
      B[j] += d;
      dB[j] += d;
    }
    ++stats.shots;
    stats.ms_shoot += shoot_clock.milliseconds();
  }
  unshot = 0;
  for (size_t i = 0; i < n; ++i) unshot += luminance(dB[i]) * pm.patches[i].area;
  stats.unshot_power = unshot;
  stats.hemicube_res = cube->res;
  stats.hemicube_renders = cube->renders;
  stats.hemicube_fragments = cube->fragments;

  const std::vector<Color>& shown = B;
  stats.ms_solve = solve.milliseconds();
  if (patches_out) {
    patches_out->radiance = shown;
    patches_out->area.resize(n);
    patches_out->emission.resize(n);
    for (size_t i = 0; i < n; ++i)
      patches_out->area[i] = pm.patches[i].area, patches_out->emission[i] = pm.patches[i].emission;
  }
  RadiositySolution sol = to_vertices(pm, shown);
  report(st.progress, 1, "radiosity");
  if (stats_out) *stats_out = stats;
  return sol;
}

Status draw_radiosity(const RadiositySolution& sol, const scene::Scene& view, int width, int height,
                      int threads, trace::TraceImage& image, double* ms) {
  Stopwatch sw;
  scene::Scene s;
  s.camera = view.camera;
  s.image.width = width, s.image.height = height;
  s.image.background = view.environment.value_or(view.image.background);
  s.ambient_light = {0, 0, 0};
  scene::Material m;
  m.name = "radiosity";
  m.color = {1, 1, 1};
  m.shading = scene::ShadingMode::Unlit;  // the vertex colours, Gouraud-interpolated
  m.two_sided = true;
  s.materials.push_back(m);
  s.meshes = sol.surfaces;
  for (size_t k = 0; k < s.meshes.size(); ++k) {
    scene::Node node;
    node.mesh = scene::MeshId(k);
    node.material = 0;
    s.nodes.push_back(node);
    s.roots.push_back(scene::NodeId(k));
  }
  auto fb =
      raster::make_framebuffer(width, height, false, 0, 8);  // 8x MSAA: edges like a box filter
  if (!fb) return fb.error();
  raster::RasterSettings rs;
  rs.threads = threads;
  rs.cull = raster::CullMode::None;  // a one-sided wall still hides what lies behind it
  auto r = raster::render(s, rs, *fb);
  if (!r) return r.error();
  image.width = width, image.height = height;
  image.pixels.resize(size_t(width) * height);
  for (int row = 0; row < height; ++row)
    for (int x = 0; x < width; ++x)
      image.pixels[size_t(row) * width + x] = fb->color(x, height - 1 - row);
  if (ms) *ms = sw.milliseconds();
  return {};
}

}  // namespace candela::light
