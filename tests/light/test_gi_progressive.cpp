// Progressive rendering (what `--time` does): samples added in passes to one accumulator.
// - passes are bit-identical for any thread count, and the accumulator counts every sample;
// - 4 passes of 4 spp give the picture of one render of 16 spp (the same Sobol points; only the
//   order of the float sums differs: within 1e-5 relative), and 16 passes of 4 spp about halve
//   the RMS error of 4 passes against a 512-spp reference (ratio in [1.5, 3.2]) on
//   examples/cornell_diffuse.json at 24x24 [~1 s in release].
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "io/scene_file.h"
#include "light/render_gi.h"

using namespace candela;
using namespace candela::trace;
using namespace candela::light;

namespace {

constexpr int kSize = 24;

std::unique_ptr<GiFrame> prepare(const scene::Scene& s, const GiSettings& g,
                                 parallel::Executor& ex) {
  auto f = prepare_gi(s, g, kSize, kSize, ex);
  EXPECT_TRUE(f.ok()) << (f.ok() ? "" : f.error().to_string());
  return f.ok() ? std::move(f).value() : nullptr;
}

GiAccumulator passes(const scene::Scene& s, const GiSettings& g, int threads, int count,
                     uint32_t spp) {
  parallel::Executor ex(threads);
  GiAccumulator acc;
  const auto frame = prepare(s, g, ex);
  if (!frame) return acc;
  for (int k = 0; k < count; ++k) render_gi_pass(*frame, g, spp, acc, ex);
  return acc;
}

double rms(const GiAccumulator& a, const TraceImage& ref) {
  double s = 0;
  for (size_t i = 0; i < ref.pixels.size(); ++i) {
    const Color d = a.mean(i) - ref.pixels[i];
    s += dot(d, d) / 3;
  }
  return std::sqrt(s / double(ref.pixels.size()));
}

scene::Scene cornell() {
  auto s = io::load_scene_file(std::string(CANDELA_EXAMPLES) + "/cornell_diffuse.json");
  EXPECT_TRUE(s.ok());
  return s.ok() ? std::move(s).value() : scene::Scene{};
}

TEST(GiProgressive, PassesAreThreadCountIndependentAndCountEverySample) {
  const scene::Scene s = cornell();
  GiSettings g;
  const GiAccumulator a = passes(s, g, 1, 3, 4), b = passes(s, g, 2, 3, 4);
  EXPECT_EQ(a.samples, 12u);
  ASSERT_EQ(a.sum.size(), size_t(kSize) * kSize);
  ASSERT_EQ(b.sum.size(), a.sum.size());
  for (size_t i = 0; i < a.sum.size(); ++i) {
    ASSERT_EQ(a.sum[i].x, b.sum[i].x) << i;
    ASSERT_EQ(a.sum[i].y, b.sum[i].y) << i;
    ASSERT_EQ(a.sum[i].z, b.sum[i].z) << i;
    ASSERT_EQ(a.sum_sq[i], b.sum_sq[i]) << i;
  }
}

TEST(GiProgressive, PassesConvergeLikeOneRender) {
  const scene::Scene s = cornell();
  GiSettings g;
  g.spp = 512;
  g.seed = 99;
  TraceImage ref;
  ASSERT_TRUE(render_gi(s, g, kSize, kSize, ref).ok());
  g.seed = 1;
  g.spp = 16;
  GiAccumulator one;
  TraceImage img;
  ASSERT_TRUE(render_gi(s, g, kSize, kSize, img, &one).ok());
  const GiAccumulator four = passes(s, g, 2, 4, 4), sixteen = passes(s, g, 2, 16, 4);
  EXPECT_EQ(four.samples, 16u);
  EXPECT_EQ(sixteen.samples, 64u);
  const double e_one = rms(one, ref), e_four = rms(four, ref), e_sixteen = rms(sixteen, ref);
  for (size_t i = 0; i < one.sum.size(); ++i) {
    const Color a = one.mean(i), b = four.mean(i);
    const float tol = 1e-5f * std::max(1.0f, max_component(a));
    ASSERT_NEAR(a.x, b.x, tol) << i;
    ASSERT_NEAR(a.y, b.y, tol) << i;
    ASSERT_NEAR(a.z, b.z, tol) << i;
  }
  EXPECT_NEAR(e_four, e_one, 1e-4 * e_one);
  EXPECT_GT(e_four / e_sixteen, 1.5);
  EXPECT_LT(e_four / e_sixteen, 3.2);
  // The accumulator's variance estimate falls with the samples too (about 4x for 4x samples).
  EXPECT_GT(four.mean_variance() / sixteen.mean_variance(), 3.0);
  EXPECT_LT(four.mean_variance() / sixteen.mean_variance(), 5.5);
}

}  // namespace
