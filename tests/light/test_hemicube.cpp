// The item-buffer hemicube (light/hemicube.h) against its reference twin (five full
// raster::render calls, trace/hemicube_reference.h) and against analytic form factors:
// - per shooter, the two F vectors differ by at most 0.5% of the hemicube in L1 (sum_j |F_j -
//   F'_j| <= 0.005; only pixel centres within float round-off of a patch edge may change
//   patch) and their sums by at most 1e-4, on the closed box and on examples/cornell_diffuse.json;
// - a differential area under a parallel coaxial disk of radius r at height h: F = r^2 / (h^2 +
//   r^2) (Howell B-13) within 1% at 256 pixels, for r / h = 0.5, 1, 2;
// - inside a closed box every shooter's form factors sum to 1 within 0.01;
// - F is bit-identical for 1 and 2 threads, and so is a whole solve.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gi_test_scenes.h"
#include "io/scene_file.h"
#include "light/hemicube.h"
#include "light/hemicube_reference.h"
#include "light/radiosity.h"
#include "light/radiosity_patches.h"

using namespace candela;
using namespace candela::trace;
using namespace candela::light;
using namespace candela::test;

namespace {

void expect_matches_reference(const PatchMesh& pm, int res, uint32_t step) {
  auto cube = make_hemicube(res, 0, pm);
  ASSERT_TRUE(cube.ok());
  scene::Scene hs = make_hemicube_scene(pm);
  std::vector<float> fast, ref;
  double worst = 0;
  for (uint32_t i = 0; i < pm.patches.size(); i += step) {
    const double sum = hemicube_form_factors(pm, i, *cube, fast);
    auto ref_sum = hemicube_form_factors_full_render(hs, pm, i, *cube, 0, ref);
    ASSERT_TRUE(ref_sum.ok()) << ref_sum.error().to_string();
    double l1 = 0;
    for (size_t j = 0; j < fast.size(); ++j) l1 += std::fabs(double(fast[j]) - ref[j]);
    worst = std::max(worst, l1);
    EXPECT_LE(l1, 0.005) << "shooter " << i;
    EXPECT_NEAR(sum, *ref_sum, 1e-4) << "shooter " << i;
  }
  std::printf("%zu patches, hemicube %d: worst L1 difference from the full render %.2e\n",
              pm.patches.size(), res, worst);
}

}  // namespace

TEST(Hemicube, ItemBufferMatchesTheFullRenderOnAClosedBox) {
  auto pm = subdivide_patches(closed_box(), 0.05f);
  ASSERT_TRUE(pm.ok());
  expect_matches_reference(*pm, 64, 5);
}

TEST(Hemicube, ItemBufferMatchesTheFullRenderOnTheCornellBox) {
  auto s = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/cornell_diffuse.json");
  ASSERT_TRUE(s.ok());
  auto pm = subdivide_patches(*s, 0.004f);
  ASSERT_TRUE(pm.ok());
  expect_matches_reference(*pm, 128, 37);
}

TEST(Hemicube, DifferentialAreaToAParallelCoaxialDisk) {
  for (const float r : {0.5f, 1.0f, 2.0f}) {
    constexpr float h = 1;
    constexpr int kSegments = 512;
    scene::Scene s;
    s.materials.push_back({});
    // The shooter: a tiny triangle at the origin facing +z, its centroid at the origin.
    const float e = 1e-3f;
    scene::Mesh shooter;
    shooter.positions = {{-e, -e, 0}, {2 * e, -e, 0}, {-e, 2 * e, 0}};
    shooter.indices = {0, 1, 2};
    add_mesh(s, shooter);
    // The disk at z = h facing down, as a fan (inscribed polygon: its area is 1e-4 short).
    scene::Mesh disk;
    disk.positions.push_back({0, 0, h});
    for (int k = 0; k < kSegments; ++k) {
      const double a = 2 * std::numbers::pi * k / kSegments;
      disk.positions.push_back({float(r * std::cos(a)), float(r * std::sin(a)), h});
    }
    for (uint32_t k = 0; k < kSegments; ++k)
      disk.indices.insert(disk.indices.end(), {0, 1 + (k + 1) % kSegments, 1 + k});
    add_mesh(s, disk);
    auto pm = subdivide_patches(s, 100.0f);
    ASSERT_TRUE(pm.ok());
    ASSERT_EQ(pm->patches.size(), size_t(1 + kSegments));
    auto cube = make_hemicube(256, 0, *pm);
    ASSERT_TRUE(cube.ok());
    std::vector<float> F;
    const double sum = hemicube_form_factors(*pm, 0, *cube, F);
    const double analytic = r * r / (h * h + r * r);
    EXPECT_NEAR(sum, analytic, 0.01 * analytic) << "r/h " << r;
    std::printf("disk r/h %.1f: hemicube %.5f analytic %.5f\n", r, sum, analytic);
  }
}

TEST(Hemicube, FormFactorsSumToOneInsideAClosedBox) {
  auto pm = subdivide_patches(closed_box(), 0.02f);
  ASSERT_TRUE(pm.ok());
  auto cube = make_hemicube(128, 0, *pm);
  ASSERT_TRUE(cube.ok());
  std::vector<float> F;
  for (uint32_t i = 0; i < pm->patches.size(); i += 3) {
    const double sum = hemicube_form_factors(*pm, i, *cube, F);
    EXPECT_NEAR(sum, 1.0, 0.01) << "patch " << i;
    EXPECT_EQ(F[i], 0.0f);
  }
}

TEST(Hemicube, BitIdenticalForAnyThreadCount) {
  auto s = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/cornell_diffuse.json");
  ASSERT_TRUE(s.ok());
  auto pm = subdivide_patches(*s, 0.004f);
  ASSERT_TRUE(pm.ok());
  auto one = make_hemicube(64, 1, *pm), two = make_hemicube(64, 2, *pm);
  ASSERT_TRUE(one.ok() && two.ok());
  std::vector<float> a, b;
  for (uint32_t i = 0; i < pm->patches.size(); i += 53) {
    hemicube_form_factors(*pm, i, *one, a);
    hemicube_form_factors(*pm, i, *two, b);
    ASSERT_EQ(a, b) << "shooter " << i;
  }
  RadiositySettings rs;
  rs.max_patch_area = 0.01f;
  rs.hemicube_res = 32;
  RadiosityPatchResult ra, rb;
  rs.threads = 1;
  ASSERT_TRUE(solve_radiosity(*s, rs, nullptr, &ra).ok());
  rs.threads = 2;
  ASSERT_TRUE(solve_radiosity(*s, rs, nullptr, &rb).ok());
  ASSERT_EQ(ra.radiance, rb.radiance);
}
