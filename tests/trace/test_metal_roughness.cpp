// glTF metallicRoughnessTexture and occlusionTexture in both renderers (shading/metal_roughness.h,
// raster/fragment/output.cpp, trace/surface_shading.cpp): on a quad whose left half is
// metallic = 1, roughness = 0 and right half metallic = 0, roughness = 1, the Whitted renderer
// mirrors a red wall on the left only, and the rasterizer shades each half by the glTF BRDF
// (shading/gltf_brdf.h) as computed by hand; each half renders exactly like an untextured
// material of the factors at those values; an occlusion texel of 0.25 at strength 1 under ambient
// light alone gives 0.25 x the ambient colour in both renderers.
#include <gtest/gtest.h>

#include "raster/pipeline.h"
#include "shading/metal_roughness.h"
#include "trace/render.h"

using namespace candela;

namespace {

constexpr int kSize = 32;
const Color kBase{0.2f, 0.3f, 0.6f};

// 2x2 texels, left column from `left`, right column from `right`; nearest, clamped, so each
// half of the quad sees exactly one texel value.
scene::TextureRef two_halves(scene::Scene& sc, scene::Texel left, scene::Texel right) {
  scene::Texture t;
  t.name = "halves";
  t.levels.push_back({2, 2, {left, right, left, right}});
  sc.textures.push_back(std::move(t));
  scene::TextureRef ref;
  ref.texture = static_cast<scene::TextureId>(sc.textures.size() - 1);
  ref.filter = scene::Filter::Nearest;
  ref.wrap_s = ref.wrap_t = scene::Wrap::Clamp;
  return ref;
}

// The square [-h, h]^2 in z = z0 facing `facing` (+1: +z, -1: -z), uv (0, 0) lower left.
scene::Mesh quad(float h, float z0, float facing = 1) {
  scene::Mesh q;
  q.positions = {{-h, -h, z0}, {h, -h, z0}, {h, h, z0}, {-h, h, z0}};
  q.normals.assign(4, {0, 0, facing});
  q.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  q.indices = facing > 0 ? std::vector<uint32_t>{0, 1, 2, 0, 2, 3}
                         : std::vector<uint32_t>{0, 2, 1, 0, 3, 2};
  return q;
}

void add(scene::Scene& sc, scene::Mesh mesh, scene::Material m) {
  sc.meshes.push_back(std::move(mesh));
  sc.materials.push_back(std::move(m));
  sc.nodes.push_back({"n",
                      Mat4::identity(),
                      static_cast<scene::MeshId>(sc.meshes.size() - 1),
                      static_cast<scene::MaterialId>(sc.materials.size() - 1),
                      {}});
  sc.roots.push_back(static_cast<scene::NodeId>(sc.nodes.size() - 1));
}

// Orthographic view of exactly [-1, 1]^2 from z = 5, one directional light travelling `light`.
scene::Scene ortho_scene(Vec3 light) {
  scene::Scene sc;
  sc.image.width = sc.image.height = kSize;
  sc.camera.projection = scene::Projection::Orthographic;
  sc.camera.ortho_height = 2;
  sc.camera.eye = {0, 0, 5};
  sc.image.background = {0, 0, 0};
  sc.materials.push_back({});  // the default material
  if (light != Vec3{}) sc.lights.push_back(scene::DirectionalLight{normalize(light), {1, 1, 1}, 1});
  return sc;
}

// A glTF material with these factors and no textures.
scene::Material from_factors(float metallic, float roughness) {
  scene::Material m;
  m.color = kBase;
  scene::MetalRoughnessModel mr;
  mr.metallic = metallic;
  mr.roughness = roughness;
  m.model = mr;
  return m;
}

scene::MetalRoughnessModel& metal_roughness(scene::Material& m) {
  return std::get<scene::MetalRoughnessModel>(m.model);
}

// Factors 1, 1 times the texture: left texel B = 1 (metallic), G = 0 (roughness); right B = 0,
// G = 1.
scene::Material textured(scene::Scene& sc) {
  scene::Material m = from_factors(1, 1);
  metal_roughness(m).metallic_roughness_texture = two_halves(sc, {0, 0, 1, 1}, {0, 1, 0, 1});
  return m;
}

trace::TraceImage whitted(const scene::Scene& sc) {
  trace::TraceSettings s;
  s.threads = 2;
  trace::TraceImage img;
  auto r = trace::render_trace(sc, s, kSize, kSize, img);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().to_string());
  return img;
}

Color raster_at(const raster::Framebuffer& fb, int x, int y) {
  const size_t i = size_t(y) * size_t(fb.width) + size_t(x);
  return {fb.r[i], fb.g[i], fb.b[i]};
}

raster::Framebuffer rasterize(const scene::Scene& sc) {
  auto fb = raster::make_framebuffer(kSize, kSize);
  EXPECT_TRUE(fb);
  auto st = raster::render(sc, raster::RasterSettings{}, *fb);
  EXPECT_TRUE(st) << (st ? "" : st.error().to_string());
  return std::move(fb).value();
}

void expect_near(Color a, Color b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

constexpr int kLeft = kSize / 4, kRight = 3 * kSize / 4, kMid = kSize / 2;

// A red, unlit wall behind the camera (z = 10, facing the quad): only mirror rays see it. The
// light comes in at 45 degrees so that shadow rays pass beside the wall.
// The quad has the textured material, or without `factors` the one built from them.
scene::Scene mirror_scene(const scene::Material* factors = nullptr) {
  scene::Scene sc = ortho_scene({-1, 0, -1});
  scene::Material wall;
  wall.color = {1, 0, 0};
  wall.shading = scene::ShadingMode::Unlit;
  add(sc, quad(1.5f, 10, -1), wall);
  add(sc, quad(1, 0), factors ? *factors : textured(sc));
  return sc;
}

}  // namespace

TEST(MetalRoughnessMapping, LoaderFactorsAtTheExtremes) {
  const shading::SpecularTerms metal = shading::metal_roughness_specular(kBase, 1, 0);
  EXPECT_FLOAT_EQ(metal.reflectivity, 1);
  EXPECT_FLOAT_EQ(metal.shininess, 4096);
  EXPECT_FLOAT_EQ(metal.ks, 0.6f);  // max(F0) = max(base), the lobe peak clamped to 1
  expect_near(metal.specular_color, kBase / 0.6f, 1e-6f);
  const shading::SpecularTerms rubber = shading::metal_roughness_specular(kBase, 0, 1);
  EXPECT_FLOAT_EQ(rubber.reflectivity, 0);
  EXPECT_FLOAT_EQ(rubber.shininess, 1);
  EXPECT_FLOAT_EQ(rubber.ks, 0.04f * 9 / (8 * kPi));
  expect_near(rubber.specular_color, {1, 1, 1}, 1e-6f);
  EXPECT_FLOAT_EQ(shading::occlusion_factor(0.25f, 1), 0.25f);
  EXPECT_FLOAT_EQ(shading::occlusion_factor(0.25f, 0), 1);
}

TEST(MetalRoughnessTexture, WhittedMirrorsOnTheMetallicHalfOnly) {
  const trace::TraceImage img = whitted(mirror_scene());
  // Left: the red wall in the mirror on top of the blue-ish Phong colour; right: no red beyond
  // the rough dielectric's faint white highlight.
  EXPECT_GT(img.at(kLeft, kMid).x, 0.9f);
  EXPECT_LT(img.at(kRight, kMid).x, kBase.x * 1.2f);
  // Each half equals the factor-built material at its texel's values.
  const scene::Material metal_m = from_factors(1, 0), rubber_m = from_factors(0, 1);
  const scene::Scene metal = mirror_scene(&metal_m), rubber = mirror_scene(&rubber_m);
  expect_near(img.at(kLeft, kMid), whitted(metal).at(kLeft, kMid), 1e-5f);
  expect_near(img.at(kRight, kMid), whitted(rubber).at(kRight, kMid), 1e-5f);
}

TEST(MetalRoughnessTexture, RasterShadesEachHalfByTheGltfBrdf) {
  // Light and view both along the normal: l = v = h = n, so F = F0, D = 1 / (pi alpha^2) and
  // V = 1 / 4, by hand.
  scene::Scene sc = ortho_scene({0, 0, -1});
  add(sc, quad(1, 0), textured(sc));
  const raster::Framebuffer fb = rasterize(sc);
  const Color ambient = sc.ambient_light * kBase;
  // Metal, roughness 0: a mirror reflects no punctual light and a metal has no diffuse part.
  expect_near(raster_at(fb, kLeft, kMid), ambient, 1e-5f);
  // Dielectric, roughness 1: (1 - 0.04) base / pi + 0.04 (1 / pi) (1 / 4).
  expect_near(raster_at(fb, kRight, kMid),
              ambient + kBase * (0.96f / kPi) + Color{1, 1, 1} * (0.01f / kPi), 1e-5f);
  // Each half renders like the material built from its texel's factors.
  for (const auto& [x, mr] :
       {std::pair{kLeft, from_factors(1, 0)}, std::pair{kRight, from_factors(0, 1)}}) {
    scene::Scene f = ortho_scene({0, 0, -1});
    add(f, quad(1, 0), mr);
    expect_near(raster_at(fb, x, kMid), raster_at(rasterize(f), x, kMid), 1e-5f);
  }
}

TEST(OcclusionTexture, QuarterOcclusionQuartersTheAmbientTermInBothRenderers) {
  scene::Scene sc = ortho_scene({});  // no lights: ambient only
  sc.ambient_light = {0.2f, 0.4f, 0.8f};
  scene::Material m = from_factors(0, 1);
  m.color = {0.5f, 0.5f, 1.0f};
  metal_roughness(m).occlusion_texture = two_halves(sc, {0.25f, 0, 0, 1}, {0.25f, 0, 0, 1});
  metal_roughness(m).occlusion_strength = 1;
  add(sc, quad(1, 0), m);
  const Color expected = sc.ambient_light * m.color * 0.25f;
  expect_near(raster_at(rasterize(sc), kMid, kMid), expected, 1e-6f);
  expect_near(whitted(sc).at(kMid, kMid), expected, 1e-6f);
  // Strength 0 leaves the ambient term whole.
  metal_roughness(sc.materials.back()).occlusion_strength = 0;
  expect_near(raster_at(rasterize(sc), kMid, kMid), sc.ambient_light * m.color, 1e-6f);
  expect_near(whitted(sc).at(kMid, kMid), sc.ambient_light * m.color, 1e-6f);
}
