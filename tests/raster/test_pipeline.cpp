// End-to-end properties of the rasterization pipeline: watertight coverage of closed meshes and
// tessellated grids, thread-count determinism, tiled == scanline, near-plane clipping, culling
// and painter's algorithm, and the stage counters.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raster/pipeline.h"
#include "scene/demo.h"
#include "scene/shapes.h"
#include "simd/targets.h"

namespace candela::raster {
namespace {

scene::Scene single_mesh_scene(scene::Mesh mesh, const Mat4& local, scene::ShadingMode mode) {
  scene::Scene sc;
  scene::Material m;
  m.shading = mode;
  sc.materials = {m};
  sc.meshes.push_back(std::move(mesh));
  sc.nodes.push_back({"mesh", local, 0, 0, {}});
  sc.roots = {0};
  sc.lights.push_back(scene::DirectionalLight{{-1, -1, -1}, {1, 1, 1}, 1});
  return sc;
}

Framebuffer render_or_die(const scene::Scene& sc, const RasterSettings& rs, int w, int h,
                          RasterStats* stats = nullptr) {
  auto fb = make_framebuffer(w, h, rs.count_overdraw);
  EXPECT_TRUE(fb.ok());
  auto st = render(sc, rs, *fb);
  EXPECT_TRUE(st.ok()) << (st.ok() ? "" : st.error().to_string());
  if (stats && st.ok()) *stats = *st;
  return std::move(fb).value();
}

std::vector<uint16_t> overdraw_rows(const Framebuffer& fb) {
  std::vector<uint16_t> v(size_t(fb.width) * fb.height);
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) v[size_t(y) * fb.width + x] = fb.overdraw[fb.index(x, y)];
  return v;
}

// A closed mesh: the front faces and the back faces each cover exactly the silhouette, every
// pixel at most once, and the two coverages are the same pixel set.
TEST(PipelineWatertight, ClosedSphereFrontAndBackCoverTheSamePixelsOnce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> angle(0, 360);
  for (int trial = 0; trial < 4; ++trial) {
    const Mat4 local = rotate_euler_xyz({angle(rng), angle(rng), angle(rng)});
    auto sc =
        single_mesh_scene(scene::make_uv_sphere(1.3f, 61, 37), local, scene::ShadingMode::Unlit);
    sc.camera.eye = {0, 0, 4};
    RasterSettings rs;
    rs.count_overdraw = true;
    rs.depth_func = DepthFunc::Always;
    rs.cull = CullMode::Back;
    const auto front = overdraw_rows(render_or_die(sc, rs, 203, 157));
    rs.cull = CullMode::Front;
    const auto back = overdraw_rows(render_or_die(sc, rs, 203, 157));
    size_t covered = 0;
    for (size_t i = 0; i < front.size(); ++i) {
      ASSERT_LE(front[i], 1) << "pixel " << i << " drawn twice by front faces";
      ASSERT_EQ(front[i], back[i]) << "front and back coverage differ at pixel " << i;
      covered += front[i];
    }
    EXPECT_GT(covered, 5000u);
  }
}

// A finely tessellated grid larger than the screen, jittered and rotated: every pixel exactly once.
TEST(PipelineWatertight, RotatedJitteredGridCoversEveryPixelOnce) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> jitter(-0.3f, 0.3f), angle(0, 360);
  for (int trial = 0; trial < 3; ++trial) {
    scene::Mesh grid;
    constexpr int kN = 41;
    for (int j = 0; j <= kN; ++j)
      for (int i = 0; i <= kN; ++i) {
        const bool edge = i == 0 || j == 0 || i == kN || j == kN;
        const float dx = edge ? 0 : jitter(rng), dy = edge ? 0 : jitter(rng);
        grid.positions.push_back({(i + dx) / kN * 6 - 3, (j + dy) / kN * 6 - 3, 0});
      }
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        const uint32_t a = j * (kN + 1) + i, b = a + 1, c = a + kN + 1, d = c + 1;
        grid.indices.insert(grid.indices.end(), {a, b, d, a, d, c});
      }
    auto sc = single_mesh_scene(std::move(grid), rotate_axis_angle({0, 0, 1}, angle(rng)),
                                scene::ShadingMode::Unlit);
    sc.camera.projection = scene::Projection::Orthographic;
    sc.camera.ortho_height = 2;
    sc.camera.eye = {0, 0, 1};
    RasterSettings rs;
    rs.count_overdraw = true;
    rs.depth_func = DepthFunc::Always;
    const auto count = overdraw_rows(render_or_die(sc, rs, 197, 131));
    for (size_t i = 0; i < count.size(); ++i) ASSERT_EQ(count[i], 1) << "pixel " << i;
  }
}

bool same_picture(const Framebuffer& a, const Framebuffer& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.depth == b.depth;
}

TEST(PipelineDeterminism, OneTwoAndSevenThreadsGiveBitIdenticalPictures) {
  const scene::Scene sc = scene::make_demo_scene();
  RasterSettings rs;
  rs.threads = 1;
  const Framebuffer one = render_or_die(sc, rs, 480, 270);
  rs.threads = 2;
  const Framebuffer two = render_or_die(sc, rs, 480, 270);
  rs.threads = 7;
  const Framebuffer seven = render_or_die(sc, rs, 480, 270);
  EXPECT_TRUE(same_picture(one, two));
  EXPECT_TRUE(same_picture(one, seven));
}

// Every ISA the dispatcher can pick (each forced) and every thread count: the same bits, for
// every shading mode and for a dense mesh of small perspective triangles.
TEST(PipelineDeterminism, EveryIsaAndThreadCountGiveBitIdenticalPictures) {
  std::vector<scene::Scene> scenes;
  for (auto shading : {scene::ShadingMode::Flat, scene::ShadingMode::Gouraud,
                       scene::ShadingMode::Phong, scene::ShadingMode::Unlit}) {
    scene::Scene sc = scene::make_demo_scene();
    for (scene::Material& m : sc.materials) m.shading = shading;
    scenes.push_back(std::move(sc));
  }
  auto dense = single_mesh_scene(scene::make_uv_sphere(1.2f, 160, 90),
                                 rotate_euler_xyz({10, 20, 0}), scene::ShadingMode::Gouraud);
  dense.camera.eye = {0, 0, 4};
  scenes.push_back(std::move(dense));
  const std::vector<simd::Target> targets = simd::available_targets();
  ASSERT_FALSE(targets.empty());
  for (size_t s = 0; s < scenes.size(); ++s) {
    RasterSettings rs;
    rs.threads = 1;
    const Framebuffer reference = render_or_die(scenes[s], rs, 301, 187);
    for (const simd::Target& target : targets) {
      simd::ScopedTarget force(target);
      for (int threads : {1, 2, 3}) {
        rs.threads = threads;
        EXPECT_TRUE(same_picture(reference, render_or_die(scenes[s], rs, 301, 187)))
            << "scene " << s << ", " << target.name << ", " << threads << " threads";
      }
    }
  }
}

TEST(PipelineRasterizers, TiledAndScanlineGiveIdenticalPictures) {
  const scene::Scene sc = scene::make_demo_scene();
  for (auto shading :
       {scene::ShadingMode::Flat, scene::ShadingMode::Gouraud, scene::ShadingMode::Phong}) {
    RasterSettings rs;
    rs.shading = shading;
    const Framebuffer tiled = render_or_die(sc, rs, 333, 201);
    rs.rasterizer = RasterizerKind::Scanline;
    const Framebuffer scan = render_or_die(sc, rs, 333, 201);
    EXPECT_TRUE(same_picture(tiled, scan));
  }
}

// A mesh of about 190k triangles: more chunks than ever wait at once and many more set-up
// triangles than one flush takes, so the tiles draw many batches; the picture and the counters
// are those of the scanline reference for any thread count.
TEST(PipelineRasterizers, ManyFlushesKeepSubmissionOrderForAnyThreadCount) {
  auto sc = single_mesh_scene(scene::make_uv_sphere(1.2f, 480, 200), rotate_euler_xyz({10, 20, 0}),
                              scene::ShadingMode::Gouraud);
  sc.camera.eye = {0, 0, 4};
  RasterSettings rs;
  rs.cull = CullMode::None;  // back faces too: every tile sees many overlapping triangles
  rs.rasterizer = RasterizerKind::Scanline;
  RasterStats ref_stats;
  const Framebuffer ref = render_or_die(sc, rs, 257, 193, &ref_stats);
  EXPECT_GT(ref_stats.triangles_submitted, 64u * 2048u);  // more than the chunks that wait
  EXPECT_GT(ref_stats.triangles_rasterized, 65536u);      // more than one flush takes
  rs.rasterizer = RasterizerKind::Tiled;
  for (int threads : {1, 2, 3}) {
    rs.threads = threads;
    RasterStats stats;
    EXPECT_TRUE(same_picture(ref, render_or_die(sc, rs, 257, 193, &stats))) << threads;
    EXPECT_EQ(stats.triangles_rasterized, ref_stats.triangles_rasterized);
    EXPECT_EQ(stats.fragments_covered, ref_stats.fragments_covered);
    EXPECT_EQ(stats.fragments_shaded, ref_stats.fragments_shaded);
  }
}

// A ground plane through and behind the camera: below the horizon every pixel is ground, above
// it none (no holes, spikes or wrap-around from vertices behind the eye).
TEST(PipelineNearPlane, GroundPlaneThroughTheCameraHasNoHolesOrSpikes) {
  auto sc = single_mesh_scene(scene::make_plane(400, 400, 3), Mat4{}, scene::ShadingMode::Unlit);
  sc.camera.eye = {0.3f, 1, 0.7f};
  sc.camera.target = {0.3f, 1, -10};
  sc.camera.fov_y_deg = 60;
  sc.camera.near = 0.05f;
  sc.camera.far = 1000;
  sc.materials[0].two_sided = true;
  RasterSettings rs;
  rs.count_overdraw = true;
  RasterStats stats;
  const int w = 160, h = 120;
  const Framebuffer fb = render_or_die(sc, rs, w, h, &stats);
  EXPECT_GT(stats.triangles_clipped, 0u);
  // Horizon: the far edge of the plane (200 units away, 1 unit below the eye) projects to
  // ndc_y = -(1/200)/tan(30 deg), i.e. a fraction of a pixel below the middle row.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uint16_t c = fb.overdraw[fb.index(x, y)];
      if (y < h / 2 - 1) {
        ASSERT_EQ(c, 1) << "hole at " << x << "," << y;
      }
      if (y >= h / 2) {
        ASSERT_EQ(c, 0) << "spike at " << x << "," << y;
      }
      ASSERT_TRUE(std::isfinite(fb.depth[fb.index(x, y)]));
    }
}

TEST(PipelineCulling, FrustumCullsInstancesOutsideAndCountsThem) {
  auto sc =
      single_mesh_scene(scene::make_cube(1), translate({100, 0, 0}), scene::ShadingMode::Flat);
  RasterStats stats;
  render_or_die(sc, RasterSettings{}, 64, 64, &stats);
  EXPECT_EQ(stats.instances, 1u);
  EXPECT_EQ(stats.instances_culled, 1u);
  EXPECT_EQ(stats.triangles_rasterized, 0u);
}

TEST(PipelineCulling, InsideInstanceSkipsClippingAndHalfTheCubeIsBackFacing) {
  auto sc = single_mesh_scene(scene::make_cube(1), rotate_euler_xyz({20, 30, 0}),
                              scene::ShadingMode::Flat);
  RasterStats stats;
  render_or_die(sc, RasterSettings{}, 64, 64, &stats);
  EXPECT_EQ(stats.instances_inside, 1u);
  EXPECT_EQ(stats.triangles_clipped, 0u);
  EXPECT_EQ(stats.triangles_submitted, 12u);
  EXPECT_EQ(stats.triangles_culled, 6u);
  EXPECT_EQ(stats.triangles_rasterized, 6u);
}

TEST(PipelineInput, NanAndOutOfRangeTrianglesAreDroppedAndCounted) {
  scene::Mesh m = scene::make_cube(1);
  m.positions[0].x = NAN;
  m.indices.insert(m.indices.end(), {1, 2, 99});
  auto sc = single_mesh_scene(std::move(m), Mat4{}, scene::ShadingMode::Flat);
  RasterStats stats;
  render_or_die(sc, RasterSettings{}, 64, 64, &stats);
  EXPECT_EQ(stats.triangles_submitted, 13u);
  EXPECT_GE(stats.triangles_invalid, 2u);  // the out-of-range one and every one using vertex 0
}

// Painter's algorithm: two overlapping quads submitted near-first; the z-buffer shows the near
// one, and so does the painter (it sorts far to near), while drawing in submission order with
// no depth test shows the far one.
TEST(PipelineHiddenSurface, PainterSortsBackToFront) {
  scene::Scene sc;
  scene::Material near_m, far_m;
  near_m.shading = far_m.shading = scene::ShadingMode::Unlit;
  near_m.color = {1, 0, 0};
  far_m.color = {0, 0, 1};
  sc.materials = {near_m, far_m};
  scene::Mesh quad;
  quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  quad.indices = {0, 1, 2, 0, 2, 3};
  sc.meshes = {quad};
  sc.nodes.push_back({"near", translate({0, 0, 1}), 0, 0, {}});
  sc.nodes.push_back({"far", translate({0.5f, 0, -1}), 0, 1, {}});
  sc.roots = {0, 1};
  const auto centre = [](const Framebuffer& fb) { return fb.color(fb.width / 2, fb.height / 2); };
  RasterSettings rs;
  EXPECT_EQ(centre(render_or_die(sc, rs, 64, 64)), (Color{1, 0, 0}));
  rs.hidden_surface = HiddenSurface::Painter;
  EXPECT_EQ(centre(render_or_die(sc, rs, 64, 64)), (Color{1, 0, 0}));
  rs.hidden_surface = HiddenSurface::ZBuffer;
  rs.depth_func = DepthFunc::Always;
  EXPECT_EQ(centre(render_or_die(sc, rs, 64, 64)), (Color{0, 0, 1}));
}

TEST(PipelineDepth, DepthOfAFacingPlaneMatchesTheProjection) {
  auto sc = single_mesh_scene(scene::make_plane(10, 10, 1), rotate_axis_angle({1, 0, 0}, 90),
                              scene::ShadingMode::Unlit);
  sc.camera.eye = {0, 0, 5};
  sc.camera.near = 1;
  sc.camera.far = 10;
  sc.materials[0].two_sided = true;
  const Framebuffer fb = render_or_die(sc, RasterSettings{}, 64, 64);
  // View depth 5 -> z_ndc = (f + n)/(f - n) - 2fn/((f - n) * 5), window z = (z_ndc + 1) / 2.
  const float z_ndc = 11.0f / 9.0f - 20.0f / (9.0f * 5.0f);
  EXPECT_NEAR(fb.depth[fb.index(32, 32)], (z_ndc + 1) / 2, 1e-6f);
}

TEST(PipelineCamera, UpParallelToViewIsAnError) {
  auto sc = single_mesh_scene(scene::make_cube(1), Mat4{}, scene::ShadingMode::Flat);
  sc.camera.eye = {0, 5, 0};
  sc.camera.up = {0, 1, 0};
  auto fb = make_framebuffer(16, 16);
  auto st = render(sc, RasterSettings{}, *fb);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("parallel"), std::string::npos);
}

TEST(PipelineFramebuffer, AbsurdSizesAreRefused) {
  EXPECT_FALSE(make_framebuffer(0, 10).ok());
  EXPECT_FALSE(make_framebuffer(-5, 10).ok());
  EXPECT_FALSE(make_framebuffer(100000, 100000).ok());
  EXPECT_TRUE(make_framebuffer(1, 1).ok());
}

}  // namespace
}  // namespace candela::raster
