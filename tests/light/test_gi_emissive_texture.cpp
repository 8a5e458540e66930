// Textured emitters in the path tracer and the photon mapper: a quad light whose emissive
// texture (4x4 texels, nearest, some black) times its factor gives the radiance must render
// like the same light split into 16 uniform quads, one per texel, each emitting factor x texel:
// - the light seen directly (camera rays: no noise but the pixel positions, which both share);
// - the floor it lights, in 8x8 blocks of pixels, within 4.5 combined standard errors
//   (from the renderer's own per-pixel variance), path tracer and photon mapper (plus the
//   photon map's own noise, which every pixel shares);
// - the triangle pick follows the texture: a light sample never lands on a black texel, and
//   the density sample_light reports equals light_pdf at the point (the MIS weights' density).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.h"
#include "gi_test_scenes.h"
#include "light/light_sampler.h"
#include "light/render_gi.h"

using namespace candela;
using namespace candela::light;
using namespace candela::test;

namespace {

constexpr int kTexels = 4;
const Color kFactor{3, 3, 3};

// Texel (i, j), i along +u (world +x), j along +v; a few black, the rest coloured.
scene::Texel texel(int i, int j) {
  if ((i + 2 * j) % 5 == 0) return {0, 0, 0, 1};
  return {0.2f + 0.25f * float(i), 0.9f - 0.2f * float(j), 0.3f + 0.15f * float((i + j) % 3), 1};
}

// A grey floor y = 0 over [-1.5, 1.5]^2 under a 1x1 light at y = 1, facing down, seen from the
// side. u runs along +x and v along +z on the light.
scene::Scene base_scene() {
  scene::Scene s;
  s.image.background = {0, 0, 0};
  s.camera.eye = {0, 0.8f, 2.4f};
  s.camera.target = {0, 0.1f, 0};
  s.camera.fov_y_deg = 60;
  scene::Material grey;
  grey.color = {0.6f, 0.6f, 0.6f};
  grey.phong()->bsdf = scene::BsdfKind::Diffuse;
  s.materials.push_back(grey);
  add_quad(s, {-1.5f, 0, -1.5f}, {-1.5f, 0, 1.5f}, {1.5f, 0, 1.5f}, {1.5f, 0, -1.5f}, 0);
  return s;
}

scene::Material lamp(Color emissive) {
  scene::Material m;
  m.color = {0, 0, 0};
  m.phong()->bsdf = scene::BsdfKind::Diffuse;
  m.emissive = emissive;
  return m;
}

// The light as one textured quad (uv (0,0) at x = -0.5, z = -0.5), made of cells x cells
// squares of two triangles each.
scene::Scene textured_light(int cells = 1) {
  scene::Scene s = base_scene();
  scene::Texture tex;
  tex.name = "emission";
  scene::MipLevel l{kTexels, kTexels, {}};
  for (int j = 0; j < kTexels; ++j)
    for (int i = 0; i < kTexels; ++i) l.texels.push_back(texel(i, j));
  tex.levels.push_back(l);
  scene::build_mipmaps(tex);
  s.textures.push_back(tex);
  scene::Material m = lamp(kFactor);
  m.emissive_texture.texture = 0;
  m.emissive_texture.filter = scene::Filter::Nearest;
  m.emissive_texture.wrap_s = m.emissive_texture.wrap_t = scene::Wrap::Clamp;
  s.materials.push_back(m);
  scene::Mesh q;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      const float u = float(i) / float(cells), v = float(j) / float(cells);
      q.positions.push_back({u - 0.5f, 1, v - 0.5f});
      q.uvs.push_back({u, v});
    }
  for (uint32_t j = 0; j < uint32_t(cells); ++j)
    for (uint32_t i = 0; i < uint32_t(cells); ++i) {
      const uint32_t a = j * uint32_t(cells + 1) + i, b = a + 1, c = b + uint32_t(cells + 1),
                     d = a + uint32_t(cells + 1);
      for (uint32_t k : {a, b, c, a, c, d}) q.indices.push_back(k);  // facing -y
    }
  add_mesh(s, std::move(q), 1);
  return s;
}

// The light as 16 uniform quads, texel (i, j) at x in [-0.5 + i/4, -0.5 + (i+1)/4], z likewise.
scene::Scene split_light() {
  scene::Scene s = base_scene();
  for (int j = 0; j < kTexels; ++j)
    for (int i = 0; i < kTexels; ++i) {
      const scene::Texel t = texel(i, j);
      s.materials.push_back(lamp(kFactor * Color{t.r, t.g, t.b}));
      const float x0 = -0.5f + float(i) / kTexels, x1 = x0 + 1.0f / kTexels;
      const float z0 = -0.5f + float(j) / kTexels, z1 = z0 + 1.0f / kTexels;
      add_quad(s, {x0, 1, z0}, {x1, 1, z0}, {x1, 1, z1}, {x0, 1, z1},
               scene::MaterialId(s.materials.size() - 1));
    }
  return s;
}

constexpr int kW = 64, kH = 48;

struct Render {
  trace::TraceImage image;
  GiAccumulator acc;
};
Render render(const scene::Scene& s, GiMethod method, int spp) {
  GiSettings g;
  g.method = method;
  g.spp = spp;
  g.threads = 2;
  g.photon.global_photons = 400000;
  g.photon.caustic_photons = 0;
  Render r;
  auto st = render_gi(s, g, kW, kH, r.image, &r.acc);
  EXPECT_TRUE(st.ok()) << (st.ok() ? "" : st.error().to_string());
  return r;
}

// Block (bx, by) of 8x8 pixels: mean luminance and its standard error from the per-pixel
// variance of the mean.
struct Block {
  double mean = 0, stderr_ = 0;
};
Block block(const Render& r, int bx, int by) {
  const double n = r.acc.samples;
  Block b;
  double var = 0;
  for (int y = by * 8; y < by * 8 + 8; ++y)
    for (int x = bx * 8; x < bx * 8 + 8; ++x) {
      const size_t i = size_t(y) * kW + size_t(x);
      const double m = color::luminance(r.acc.sum[i]) / n;
      b.mean += m;
      var += std::max(0.0, (r.acc.sum_sq[i] / n - m * m) / (n - 1));
    }
  b.mean /= 64;
  b.stderr_ = std::sqrt(var) / 64;
  return b;
}

// Blocks agree within `sigmas` combined standard errors plus `map_noise` of their mean (the
// photon map's own noise: every pixel reads one map, so the per-pixel variance misses it), and
// the whole picture's mean within `sigmas` standard errors plus map_noise / 5 (more photons).
void expect_same_picture(GiMethod method, int spp, double sigmas, double map_noise) {
  const Render a = render(textured_light(), method, spp);
  const Render b = render(split_light(), method, spp);
  int compared = 0;
  double sum_a = 0, sum_b = 0, var = 0;
  for (int by = 0; by < kH / 8; ++by)
    for (int bx = 0; bx < kW / 8; ++bx) {
      const Block ta = block(a, bx, by), tb = block(b, bx, by);
      const double se = std::hypot(ta.stderr_, tb.stderr_);
      EXPECT_NEAR(ta.mean, tb.mean, sigmas * se + map_noise * tb.mean + 1e-4)
          << "block " << bx << "," << by << " (" << ta.mean << " vs " << tb.mean << ")";
      compared += ta.mean > 0.01;
      sum_a += ta.mean, sum_b += tb.mean, var += se * se;
    }
  EXPECT_NEAR(sum_a, sum_b, sigmas * std::sqrt(var) + map_noise / 5 * sum_b);
  EXPECT_GE(compared, 26);  // the lit floor and the light fill most blocks
}

// Camera rays that hit the light: the emitter seen directly, the same radiance both ways.
TEST(GiEmissiveTexture, LightSeenDirectlyShowsItsTexels) {
  scene::Scene a = textured_light(), b = split_light();
  for (scene::Scene* s : {&a, &b}) {  // look straight up at the light from below
    s->camera.eye = {0, 0.2f, 0};
    s->camera.target = {0, 1, 0};
    s->camera.up = {0, 0, -1};
    s->camera.fov_y_deg = 60;
  }
  const Render ra = render(a, GiMethod::Path, 4), rb = render(b, GiMethod::Path, 4);
  double diff = 0, total = 0;
  for (size_t i = 0; i < ra.image.pixels.size(); ++i) {
    const Color d = ra.image.pixels[i] - rb.image.pixels[i];
    diff += std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
    total += max_component(rb.image.pixels[i]);
  }
  EXPECT_GT(total / double(ra.image.pixels.size()), 0.5);  // the light fills much of the view
  // Only pixels on texel edges may differ (where a sample falls a rounding off the edge).
  EXPECT_LT(diff / total, 0.01);
}

TEST(GiEmissiveTexture, PathTracedLikeTheLightSplitPerTexel) {
  expect_same_picture(GiMethod::Path, 64, 4.5, 0);
}

TEST(GiEmissiveTexture, PhotonMappedLikeTheLightSplitPerTexel) {
  // 4 10^5 photons, k = 100: the two maps differ by up to 11% in the dimmest lit blocks.
  expect_same_picture(GiMethod::Photon, 16, 4.5, 0.15);
}

// Light samples from p on the light of `cells` x cells squares: how many of n had radiance, each
// checked against light_pdf at the hit a ray toward the point finds.
int check_light_samples(const scene::Scene& s, int n) {
  parallel::Executor ex(1);
  auto ts = trace::build_trace_scene(s, trace::AccelKind::Bvh, false, ex);
  EXPECT_TRUE(ts.ok());
  const LightSet l = build_light_set(*ts);
  EXPECT_EQ(l.area.size(), 1u);
  SampleRng rng{7};
  const Vec3 p{0.1f, 0.3f, -0.2f};
  int lit = 0;
  for (int k = 0; k < n; ++k) {
    LightSample ls;
    if (!sample_light(l, p, rng.next(), rng.next(), rng.next(), ls)) continue;
    ++lit;
    EXPECT_GT(max_component(ls.li), 0);
    const trace::Ray ray{p, ls.point - p, 1.01f};
    trace::SceneHit hit;
    EXPECT_TRUE(trace::intersect(*ts, ray, hit));
    const trace::SurfacePoint sp = trace::surface_point(*ts, ray, hit);
    EXPECT_NEAR(light_pdf(l, 0, hit.triangle, p, sp.p, sp.ng), ls.pdf, 2e-3f * ls.pdf);
  }
  return lit;
}

TEST(GiEmissiveTexture, TrianglesArePickedByTexturedPowerWithConsistentDensities) {
  // One square of two triangles per texel: each triangle's lookups all read its texel.
  const scene::Scene s = textured_light(kTexels);
  parallel::Executor ex(1);
  auto ts = trace::build_trace_scene(s, trace::AccelKind::Bvh, false, ex);
  ASSERT_TRUE(ts.ok());
  const LightSet l = build_light_set(*ts);
  ASSERT_EQ(l.area.size(), 1u);
  // Power: pi times the integral of luminance; the texture's mean over the quad's unit area.
  double mean = 0;
  for (int j = 0; j < kTexels; ++j)
    for (int i = 0; i < kTexels; ++i) {
      const scene::Texel t = texel(i, j);
      mean += color::luminance(kFactor * Color{t.r, t.g, t.b}) / (kTexels * kTexels);
    }
  // Exact but for the black triangles' floor (1e-4 of the brightest each).
  EXPECT_NEAR(light_power(l, 0), kPi * mean, 1e-3 * kPi * mean);
  // Two triangles: a quarter of the quad's area is black texels, where samples bring nothing.
  // 3 of 16 texels are black, split evenly between them: 13/16 of 4000 (binomial sigma 25).
  EXPECT_NEAR(check_light_samples(textured_light(), 4000), 3250, 150);
  // A square of two triangles per texel: the black ones are (all but) never picked.
  EXPECT_GE(check_light_samples(s, 4000), 3996);
}

}  // namespace
