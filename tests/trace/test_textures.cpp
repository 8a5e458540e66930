// Textures in the ray tracers (surface_shading.h, ray_cone.h): a textured quad traced by the
// Whitted renderer matches the rasterizer's picture; a Mask texture cuts exactly the holes its
// alpha says, for camera and shadow rays; Blend at alpha 0.5 is the mean of the surface and the
// background; the ray cone's level rises with distance along a receding plane and agrees with
// the rasterizer's derivative-based level near the camera; a flat normal map changes nothing
// and a tilted one tilts the shading normal by its angle; the path tracer skips Mask holes and
// passes Blend surfaces with probability 1 - alpha; textured, alpha-tested pictures are
// bit-identical for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "cli/golden.h"
#include "light/render_gi.h"
#include "raster/pipeline.h"
#include "shading/texture.h"
#include "trace/render.h"
#include "trace/surface_shading.h"

using namespace candela;
using namespace candela::trace;

namespace {

// n x n texels; texel (i, j) from f(i, j).
template <class F>
scene::Texture make_texture(int n, F f) {
  scene::Texture t;
  t.name = "test";
  scene::MipLevel l{n, n, {}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) l.texels.push_back(f(i, j));
  t.levels.push_back(std::move(l));
  scene::build_mipmaps(t);
  return t;
}

// The square [-h, h]^2 in z = z0 facing +z, uv (0, 0) at the lower left, (1, 1) upper right.
scene::Mesh quad(float h = 1, float z0 = 0) {
  scene::Mesh q;
  q.positions = {{-h, -h, z0}, {h, -h, z0}, {h, h, z0}, {-h, h, z0}};
  q.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  q.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  q.indices = {0, 1, 2, 0, 2, 3};
  return q;
}

void add_instance(scene::Scene& sc, uint32_t mesh, uint32_t material,
                  Mat4 local = Mat4::identity()) {
  sc.nodes.push_back({"n", local, mesh, material, {}});
  sc.roots.push_back(static_cast<scene::NodeId>(sc.nodes.size() - 1));
}

// An orthographic camera on +z whose view is exactly the quad [-1, 1]^2.
scene::Scene ortho_scene() {
  scene::Scene sc;
  sc.camera.projection = scene::Projection::Orthographic;
  sc.camera.ortho_height = 2;
  sc.camera.eye = {0, 0, 5};
  sc.image.background = {0.1f, 0.2f, 0.3f};
  return sc;
}

TraceImage trace_image(const scene::Scene& sc, int w, int h, TraceStats* stats = nullptr) {
  TraceSettings s;
  s.threads = 2;
  TraceImage img;
  auto r = render_trace(sc, s, w, h, img);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().to_string());
  if (stats && r.ok()) *stats = *r;
  return img;
}

// A checker of 8x8-texel cells over a smooth gradient, so that both the texel pattern and the
// filtering show.
scene::Texture pattern_texture() {
  return make_texture(64, [](int i, int j) {
    const bool odd = ((i / 8) + (j / 8)) & 1;
    const float g = static_cast<float>(i) / 63.0f;
    return odd ? scene::Texel{0.9f, 0.8f * g + 0.1f, 0.2f, 1}
               : scene::Texel{0.15f, 0.3f, 0.9f - 0.6f * g, 1};
  });
}

TEST(TraceTexture, WhittedMatchesTheRasterizerOnATexturedQuad) {
  scene::Scene sc;
  sc.camera.eye = {0.6f, 1.2f, 3.2f};
  sc.camera.target = {0, 0, 0};
  sc.camera.fov_y_deg = 50;
  sc.image.background = {0.05f, 0.05f, 0.1f};
  sc.ambient_light = {0.2f, 0.2f, 0.2f};
  sc.lights.push_back(scene::DirectionalLight{{-0.3f, -0.5f, -1}, {1, 1, 1}, 1});
  sc.textures.push_back(pattern_texture());
  scene::Material m;
  m.color = {1, 1, 1};
  m.color_texture.texture = 0;
  m.phong()->ks = 0.3f;
  sc.materials = {m};
  sc.meshes = {quad(1.2f)};
  add_instance(sc, 0, 0);
  const int w = 160, h = 120;
  auto fb = raster::make_framebuffer(w, h);
  ASSERT_TRUE(fb);
  ASSERT_TRUE(raster::render(sc, raster::RasterSettings{}, *fb));
  const test::ImageDiff d = test::compare(raster::to_srgb8(*fb), to_srgb8(trace_image(sc, w, h)));
  // Stated threshold: RMSE under 1 and under 0.5% of pixels off by more than 8 (measured 0.29
  // and 0.07%: a few cell edges, where the two renderers' levels of detail differ by a fraction
  // of a level); an unsampled or flipped texture puts most of the quad off.
  EXPECT_LT(d.rmse, 1.0);
  EXPECT_LT(d.large_fraction, 0.005);
}

// Alpha 1 on the even cells of a 4x4 checker, 0 on the odd ones; nearest filtering.
scene::Scene mask_scene() {
  scene::Scene sc = ortho_scene();
  sc.textures.push_back(make_texture(4, [](int i, int j) {
    return scene::Texel{1, 1, 1, ((i + j) & 1) ? 0.0f : 1.0f};
  }));
  scene::Material m;
  m.shading = scene::ShadingMode::Unlit;
  m.color = {0.9f, 0.5f, 0.1f};
  m.color_texture.texture = 0;
  m.color_texture.filter = scene::Filter::Nearest;
  m.alpha_mode = scene::AlphaMode::Mask;
  sc.materials = {m};
  sc.meshes = {quad()};
  add_instance(sc, 0, 0);
  return sc;
}

TEST(TraceTexture, MaskCutsExactlyTheTransparentTexels) {
  const scene::Scene sc = mask_scene();
  const int n = 64;  // 16 pixels per texel
  TraceStats stats;
  const TraceImage img = trace_image(sc, n, n, &stats);
  uint64_t holes = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const bool hole = ((x / 16) + (y / 16)) & 1;
      holes += hole;
      EXPECT_EQ(img.at(x, n - 1 - y), hole ? sc.image.background : sc.materials[0].color)
          << x << "," << y;
    }
  EXPECT_EQ(stats.rays.alpha, holes);  // one pass-through per hole pixel, none elsewhere
}

TEST(TraceTexture, TexturedAlphaPicturesAreTheSameForAnyThreadCount) {
  scene::Scene sc = mask_scene();
  sc.materials[0].color_texture.filter = scene::Filter::Trilinear;
  sc.camera.projection = scene::Projection::Perspective;  // cones with spread, many levels
  sc.camera.eye = {0.5f, -1.5f, 2};
  sc.materials[0].two_sided = true;
  TraceSettings s;
  s.spp = 4;
  TraceImage one, three;
  s.threads = 1;
  ASSERT_TRUE(render_trace(sc, s, 48, 40, one).ok());
  s.threads = 3;
  ASSERT_TRUE(render_trace(sc, s, 48, 40, three).ok());
  EXPECT_EQ(std::memcmp(one.pixels.data(), three.pixels.data(), one.pixels.size() * sizeof(Color)),
            0);
}

TEST(TraceTexture, ShadowRaysPassThroughMaskHoles) {
  const scene::Scene sc = mask_scene();
  parallel::Executor ex(1);
  auto ts = build_trace_scene(sc, AccelKind::Bvh, false, ex);
  ASSERT_TRUE(ts.ok());
  ASSERT_TRUE(ts->instances[0].alpha_tested);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      // A shadow ray from below the quad to a point light above it, through texel (i, j).
      const Vec3 at{-0.75f + 0.5f * i, -0.75f + 0.5f * j, 0};
      Ray r;
      r.o = at - Vec3{0.1f, 0.2f, 1};
      r.d = Vec3{0.2f, 0.4f, 2};  // t = 1 reaches the light
      r.t_max = 1;
      EXPECT_EQ(occluded(*ts, r), ((i + j) & 1) == 0) << i << "," << j;
    }
  // An opaque copy of the material blocks every one of them (the flag is off).
  scene::Scene opaque = sc;
  opaque.materials[0].alpha_mode = scene::AlphaMode::Opaque;
  auto to = build_trace_scene(opaque, AccelKind::Bvh, false, ex);
  ASSERT_TRUE(to.ok());
  EXPECT_FALSE(to->instances[0].alpha_tested);
}

TEST(TraceTexture, ShadowOfAMaskQuadHasItsHoles) {
  // A lit floor under the Mask quad, light and camera straight above: through each hole the
  // camera sees floor that the light reaches through the same hole (black if shadow rays
  // ignored the cut-outs).
  scene::Scene sc = mask_scene();
  sc.ambient_light = {0, 0, 0};
  sc.lights.push_back(scene::DirectionalLight{{0, 0, -1}, {1, 1, 1}, 1});
  scene::Material floor;
  floor.color = {0.5f, 0.5f, 0.5f};
  floor.phong()->ka = 0;
  sc.materials.push_back(floor);
  sc.meshes.push_back(quad(1, -1));
  add_instance(sc, 1, 1);
  const int n = 64;
  const TraceImage img = trace_image(sc, n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      if (!(((x / 16) + (y / 16)) & 1)) continue;  // holes only: the floor is seen through them
      const Color c = img.at(x, n - 1 - y);
      EXPECT_NEAR(c.x, 0.5f, 1e-5f) << x << "," << y;  // lit: kd * N.L * colour = 0.5
    }
}

TEST(TraceTexture, BlendAtHalfAlphaIsTheMeanOfSurfaceAndBackground) {
  scene::Scene sc = ortho_scene();
  scene::Material m;
  m.shading = scene::ShadingMode::Unlit;
  m.color = {0.9f, 0.5f, 0.1f};
  m.opacity = 0.5f;
  m.alpha_mode = scene::AlphaMode::Blend;
  sc.materials = {m};
  sc.meshes = {quad()};
  add_instance(sc, 0, 0);
  TraceStats stats;
  const TraceImage img = trace_image(sc, 16, 16, &stats);
  const Color want = (m.color + sc.image.background) * 0.5f;
  for (const Color& c : img.pixels) {
    EXPECT_NEAR(c.x, want.x, 1e-6f);
    EXPECT_NEAR(c.y, want.y, 1e-6f);
    EXPECT_NEAR(c.z, want.z, 1e-6f);
  }
  EXPECT_EQ(stats.rays.alpha, 16u * 16u);
}

TEST(TraceTexture, RayConeLevelRisesWithDistanceAndMatchesTheRasterizerNearby) {
  scene::Scene sc;
  sc.camera.eye = {0, 1, 0};
  sc.camera.target = {0, 0.6f, -4};
  sc.camera.fov_y_deg = 40;
  sc.textures.push_back(make_texture(256, [](int i, int j) {
    return scene::Texel{float((i ^ j) & 1), 0.5f, 0.5f, 1};
  }));
  scene::Material m;
  m.color_texture.texture = 0;
  sc.materials = {m};
  scene::Mesh ground;  // y = 0, 200 units deep, uv repeating every 2 units
  ground.positions = {{-100, 0, 0.5f}, {100, 0, 0.5f}, {100, 0, -200}, {-100, 0, -200}};
  ground.uvs = {{0, 0}, {100, 0}, {100, 100.25f}, {0, 100.25f}};
  ground.indices = {0, 1, 2, 0, 2, 3};
  sc.meshes = {ground};
  add_instance(sc, 0, 0);
  const int w = 64, h = 64;
  parallel::Executor ex(1);
  auto ts = build_trace_scene(sc, AccelKind::Bvh, false, ex);
  ASSERT_TRUE(ts.ok());
  auto cam = make_camera_rays(sc.camera, w, h);
  ASSERT_TRUE(cam.ok());
  const auto uv_at = [&](float wx, float wy, Vec2& uv) {
    const Ray r = camera_ray(*cam, wx, wy);
    SceneHit hit;
    if (!intersect(*ts, r, hit)) return false;
    uv = surface_point(*ts, r, hit).uv;
    return true;
  };
  float prev = -INFINITY;
  int rows = 0;
  for (int y = 0; y < h; ++y) {  // bottom (nearest) to top (farthest)
    const float wx = w / 2 + 0.5f, wy = y + 0.5f;
    const Ray r = camera_ray(*cam, wx, wy);
    // As the integrators do it: find_surface's distance sizes the camera ray's cone.
    SurfaceHit h;
    uint64_t passes = 0;
    const RayCone cone = camera_ray_cone(make_camera_cone(*cam), r);
    if (!find_surface(*ts, r, cone, nullptr, h, passes)) break;  // above the horizon
    const SurfacePoint sp = surface_point(*ts, h.segment, h.hit);
    const float lod = shade_surface(*ts, sp, r.d, cone.at(h.distance)).lod;
    EXPECT_GE(lod, prev) << "row " << y;
    prev = lod;
    ++rows;
    if (y == 0) {
      // The rasterizer's level: OpenGL's rho from the uv derivatives across one pixel (central
      // differences of the exact ray-plane uv).
      Vec2 xl, xr, yd, yu;
      ASSERT_TRUE(uv_at(wx - 0.5f, wy, xl) && uv_at(wx + 0.5f, wy, xr) &&
                  uv_at(wx, wy - 0.5f, yd) && uv_at(wx, wy + 0.5f, yu));
      const float raster = shading::texture_lod(sc.textures[0], xr - xl, yu - yd);
      EXPECT_NEAR(lod, raster, 0.5f);
      EXPECT_GT(raster, 0.5f);  // minified: the comparison is about a real mip level
    }
  }
  EXPECT_GT(rows, h / 2);
  EXPECT_GT(prev, 6.0f);  // far rows reach coarse levels
}

// The path tracer: a black diffuse quad before a white environment. Its Mask holes show the
// environment exactly and its solid cells nothing; at Blend alpha 0.5 half the samples pass.
TEST(TraceTexture, PathTracerSkipsMaskHolesAndPassesBlendHalfTheTime) {
  scene::Scene sc = mask_scene();
  sc.environment = Color{1, 1, 1};
  sc.materials[0].color = {0, 0, 0};
  sc.materials[0].phong()->bsdf = scene::BsdfKind::Diffuse;
  light::GiSettings g;
  g.spp = 4;
  g.threads = 2;
  const int n = 32;  // 8 pixels per texel
  TraceImage img;
  auto r = light::render_gi(sc, g, n, n, img);
  ASSERT_TRUE(r.ok());
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const bool hole = ((x / 8) + (y / 8)) & 1;
      EXPECT_EQ(img.at(x, n - 1 - y).x, hole ? 1.0f : 0.0f) << x << "," << y;
    }

  sc.materials[0].color_texture = {};
  sc.materials[0].alpha_mode = scene::AlphaMode::Blend;
  sc.materials[0].opacity = 0.5f;
  g.spp = 64;
  auto rb = render_gi(sc, g, n, n, img);
  ASSERT_TRUE(rb.ok());
  double mean = 0;
  for (const Color& c : img.pixels) mean += c.x;
  mean /= double(img.pixels.size());
  // 65536 Bernoulli(0.5) samples: standard deviation 0.002, so 0.01 is five of them.
  EXPECT_NEAR(mean, 0.5, 0.01);
  EXPECT_GT(rb->rays.alpha, 0u);
}

// A lit quad with a constant normal map of texel rgb.
scene::Scene normal_map_scene(Vec3 rgb, bool with_map) {
  scene::Scene sc;
  sc.camera.eye = {0.3f, 0.2f, 3};
  sc.ambient_light = {0.1f, 0.1f, 0.1f};
  sc.lights.push_back(scene::PointLight{{1, 1.5f, 2}, {1, 1, 1}, 1, {}});
  sc.textures.push_back(make_texture(4, [&](int, int) {
    return scene::Texel{rgb.x, rgb.y, rgb.z, 1};
  }));
  scene::Material m;
  m.color = {0.7f, 0.6f, 0.5f};
  m.phong()->ks = 0.5f;
  if (with_map) m.normal_texture.texture = 0;
  sc.materials = {m};
  sc.meshes = {quad()};
  add_instance(sc, 0, 0);
  return sc;
}

TEST(TraceTexture, FlatNormalMapLeavesShadingUnchanged) {
  const TraceImage plain = trace_image(normal_map_scene({0.5f, 0.5f, 1}, false), 48, 48);
  const TraceImage mapped = trace_image(normal_map_scene({0.5f, 0.5f, 1}, true), 48, 48);
  ASSERT_EQ(plain.pixels.size(), mapped.pixels.size());
  for (size_t i = 0; i < plain.pixels.size(); ++i) {
    EXPECT_NEAR(plain.pixels[i].x, mapped.pixels[i].x, 1e-5f);
    EXPECT_NEAR(plain.pixels[i].y, mapped.pixels[i].y, 1e-5f);
    EXPECT_NEAR(plain.pixels[i].z, mapped.pixels[i].z, 1e-5f);
  }
}

TEST(TraceTexture, TiltedNormalMapTiltsTheShadingNormalByItsAngle) {
  const float theta = 30 * kPi / 180;
  // Tangent-space (sin, 0, cos): tilted toward +u, which runs along world +x on this quad;
  // the quad is rotated so that the frame is not the world axes.
  scene::Scene sc =
      normal_map_scene({0.5f + 0.5f * std::sin(theta), 0.5f, 0.5f + 0.5f * std::cos(theta)}, true);
  sc.nodes[0].local = rotate_euler_xyz({-17, 23, 0});
  parallel::Executor ex(1);
  auto ts = build_trace_scene(sc, AccelKind::Bvh, false, ex);
  ASSERT_TRUE(ts.ok());
  const Mat4& M = sc.nodes[0].local;
  const Vec3 u_world = normalize(transform_vector(M, {1, 0, 0}));
  for (const Vec2 at : {Vec2{0.2f, 0.3f}, Vec2{-0.5f, -0.6f}}) {
    const Vec3 target = transform_point(M, {at.x, at.y, 0});
    Ray r;
    r.o = target + transform_vector(M, {0.1f, 0.2f, 3});
    r.d = normalize(target - r.o);
    SceneHit hit;
    ASSERT_TRUE(intersect(*ts, r, hit));
    const SurfacePoint sp = surface_point(*ts, r, hit);
    const SurfaceShading sh = shade_surface(*ts, sp, r.d, 0);
    const float angle = std::acos(std::clamp(dot(sh.ns, sp.ns), -1.0f, 1.0f));
    EXPECT_NEAR(angle, theta, 1e-4f);
    EXPECT_NEAR(dot(sh.ns, u_world), std::sin(theta), 1e-4f);  // toward +u
  }
}

}  // namespace
