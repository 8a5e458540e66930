// Radiosity (progressive refinement, hemicube form factors drawn by the rasterizer) against
// analytic answers and the path tracer (release build times in brackets; ASan+UBSan ~10x):
// - inside a closed unit box every patch's hemicube form factors sum to <= 1 and >= 0.98
//   (192 patches, 64-pixel hemicube) [< 0.1 s];
// - two directly opposed unit squares one unit apart: the patch-summed F_12 within 3% of the
//   analytic 0.19982 (Howell C-11) and reciprocity A_1 F_12 = A_2 F_21 within 2% [< 0.1 s];
// - energy: emitted power <= sum B_i A_i <= emitted / (1 - max reflectance) on the Cornell box;
// - radiosity vs path tracer mean colour of the walls of examples/cornell_diffuse.json (64x64;
//   path 32 spp; radiosity patch area 0.004 m^2 (~550 patches), 64-pixel hemicube, the default
//   stop at <= 1% of the emitted power unshot): within 12% + 0.01 per channel [~2 s];
// - save -> load round trip draws bit-identically.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "gi_test_scenes.h"
#include "io/radiosity_file.h"
#include "io/scene_file.h"
#include "light/hemicube.h"
#include "light/radiosity.h"
#include "light/radiosity_patches.h"
#include "light/render_gi.h"

using namespace candela;
using namespace candela::trace;
using namespace candela::light;
using namespace candela::test;

namespace {

double opposed_squares_ff(double x) {  // Howell C-11 for X = Y = a / c
  const double y = x, pi = std::numbers::pi;
  return 2 / (pi * x * y) *
         (0.5 * std::log((1 + x * x) * (1 + y * y) / (1 + x * x + y * y)) +
          x * std::sqrt(1 + y * y) * std::atan(x / std::sqrt(1 + y * y)) +
          y * std::sqrt(1 + x * x) * std::atan(y / std::sqrt(1 + x * x)) - x * std::atan(x) -
          y * std::atan(y));
}

TraceImage path_render(const scene::Scene& s, int w, int h, int spp) {
  GiSettings g;
  g.spp = spp;
  TraceImage img;
  auto r = render_gi(s, g, w, h, img);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().to_string());
  return img;
}

}  // namespace

TEST(GiRadiosity, FormFactorsSumToOneInsideAClosedBox) {
  const scene::Scene s = closed_box();
  auto pm = subdivide_patches(s, 0.05f);
  ASSERT_TRUE(pm.ok()) << pm.error().to_string();
  EXPECT_EQ(pm->patches.size(), 6u * 32u);
  for (const Patch& p : pm->patches) EXPECT_LE(p.area, 0.05f * 1.0001f);
  auto cube = make_hemicube(64, 1, *pm);
  ASSERT_TRUE(cube.ok());
  std::vector<float> F;
  for (uint32_t i = 0; i < pm->patches.size(); i += 7) {
    const double sum = hemicube_form_factors(*pm, i, *cube, F);
    EXPECT_LE(sum, 1.0 + 1e-5) << "patch " << i;
    EXPECT_GE(sum, 0.98) << "patch " << i;
    EXPECT_EQ(F[i], 0.0f);
  }
}

TEST(GiRadiosity, OpposedSquaresMatchTheAnalyticFormFactorAndReciprocity) {
  scene::Scene s;
  s.materials.push_back({});
  add_quad_facing(s, {0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, {0.5f, 1, 0.5f});
  add_quad_facing(s, {0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}, {0.5f, 0, 0.5f});
  auto pm = subdivide_patches(s, 1.0f / 32);
  ASSERT_TRUE(pm.ok());
  ASSERT_EQ(pm->surfaces.size(), 2u);
  auto cube = make_hemicube(128, 1, *pm);
  ASSERT_TRUE(cube.ok());
  std::vector<float> F;
  double af[2] = {0, 0}, area[2] = {0, 0};  // sum_i A_i F_i,other of each square
  for (uint32_t i = 0; i < pm->patches.size(); ++i) {
    hemicube_form_factors(*pm, i, *cube, F);
    const uint32_t si = pm->patches[i].surface;
    double to_other = 0;
    for (uint32_t j = 0; j < F.size(); ++j)
      if (pm->patches[j].surface != si) to_other += F[j];
    af[si] += pm->patches[i].area * to_other;
    area[si] += pm->patches[i].area;
  }
  const double analytic = opposed_squares_ff(1.0);
  EXPECT_NEAR(analytic, 0.19982, 1e-4);
  EXPECT_NEAR(af[0] / area[0], analytic, 0.03 * analytic);
  EXPECT_NEAR(af[1] / area[1], analytic, 0.03 * analytic);
  EXPECT_NEAR(af[0], af[1], 0.02 * af[0]);  // A_1 F_12 = A_2 F_21
}

TEST(GiRadiosity, EnergyIsBounded) {
  auto s = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/cornell_diffuse.json");
  ASSERT_TRUE(s.ok());
  RadiositySettings rs;
  rs.max_patch_area = 0.01f;
  rs.hemicube_res = 64;
  rs.threshold = 0.001f;
  RadiosityStats st;
  RadiosityPatchResult pr;
  auto sol = solve_radiosity(*s, rs, &st, &pr);
  ASSERT_TRUE(sol.ok()) << sol.error().to_string();
  double emitted = 0, total = 0;
  for (size_t i = 0; i < pr.area.size(); ++i) {
    const Color e = pr.emission[i], b = pr.radiance[i];
    emitted += (e.x + e.y + e.z) / 3 * pr.area[i];
    total += (b.x + b.y + b.z) / 3 * pr.area[i];
    for (int c = 0; c < 3; ++c) EXPECT_GE(b[c], e[c]);
  }
  EXPECT_GT(emitted, 0);
  EXPECT_GE(total, emitted);
  EXPECT_LE(total, emitted / (1 - 0.78));  // brightest reflectance: the light's 0.78
  EXPECT_LE(st.unshot_fraction(), 0.001 * 1.0001);
  EXPECT_GT(st.shots, 0u);
  EXPECT_EQ(st.hemicube_renders, 5 * st.shots);
}

TEST(GiRadiosity, AgreesWithThePathTracerOnTheDiffuseCornellBox) {
  auto s = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/cornell_diffuse.json");
  ASSERT_TRUE(s.ok());
  RadiositySettings rs;
  rs.max_patch_area = 0.004f;
  rs.hemicube_res = 64;
  RadiosityStats st;  // the default stop: at most 1% of the emitted power unshot
  auto sol = solve_radiosity(*s, rs, &st);
  ASSERT_TRUE(sol.ok()) << sol.error().to_string();
  TraceImage rad;
  ASSERT_TRUE(draw_radiosity(*sol, *s, 64, 64, 0, rad).ok());
  const TraceImage path = path_render(*s, 64, 64, 32);
  struct Region {
    const char* name;
    int x0, y0, x1, y1;
  };
  // The pixel boxes of test_gi_render.cpp (64x64, top row first), except that the back wall's
  // starts at row 12, not 10: rows 10-11 hold the light's edge and the ceiling, where point-
  // sampled raster coverage and the path tracer's box filter legitimately differ.
  const Region walls[] = {{"left (red)", 2, 20, 7, 45},
                          {"right (green)", 57, 20, 62, 45},
                          {"back", 20, 12, 44, 20},
                          {"ceiling", 25, 2, 39, 5},
                          {"floor", 15, 59, 25, 63}};
  for (const Region& r : walls) {
    Color a, b;
    int n = 0;
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) a += path.at(x, y), b += rad.at(x, y), ++n;
    a = a / float(n), b = b / float(n);
    std::printf("%-14s path %.4f %.4f %.4f  radiosity %.4f %.4f %.4f\n", r.name, a.x, a.y, a.z, b.x,
                b.y, b.z);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(a[c], b[c], 0.12f * a[c] + 0.01f) << r.name << " channel " << c;
  }
  std::printf("patches %zu shots %zu solve %.1f ms unshot %.4f\n", st.patches, st.shots,
              st.ms_solve, st.unshot_fraction());
  EXPECT_LE(st.unshot_fraction(), 0.01);
  EXPECT_GT(st.unshot_fraction(), 0.0);
}

TEST(GiRadiosity, SaveLoadRoundTripDrawsIdentically) {
  auto s = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/cornell_diffuse.json");
  ASSERT_TRUE(s.ok());
  RadiositySettings rs;
  rs.max_patch_area = 0.01f;
  rs.hemicube_res = 32;
  rs.threshold = 0.05f;
  auto sol = solve_radiosity(*s, rs);
  ASSERT_TRUE(sol.ok());
  const std::string file =
      (std::filesystem::temp_directory_path() / "candela_test_radiosity.txt").string();
  ASSERT_TRUE(io::save_radiosity(file, sol->surfaces).ok());
  auto back = io::load_radiosity(file);
  ASSERT_TRUE(back.ok()) << back.error().to_string();
  std::remove(file.c_str());
  TraceImage a, b;
  ASSERT_TRUE(draw_radiosity(*sol, *s, 32, 32, 1, a).ok());
  ASSERT_TRUE(draw_radiosity(RadiositySolution{*back}, *s, 32, 32, 1, b).ok());
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << i;
  EXPECT_FALSE(io::load_radiosity(file).ok());
}
