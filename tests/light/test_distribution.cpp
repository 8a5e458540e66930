// Piecewise-constant distributions (src/light/distribution2d.*):
// - 1D: the discrete probabilities are func / sum exactly (to float rounding) and sum to 1;
// - 2D over a 16x8 function with zero cells: the density integrates to 1 over the unit square,
//   the density returned with a sample equals pdf() at that point, and a histogram of 1e6
//   samples matches the function by Pearson's chi-square (127 degrees of freedom among the
//   non-zero cells: accepted below 127 + 6 sqrt(2 * 127) = 223, a 6-sigma bound); zero cells
//   receive no sample;
// - an all-zero function falls back to uniform.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "light/distribution2d.h"

using namespace candela;
using namespace candela::light;

TEST(Distribution, DiscreteProbabilitiesAreProportional) {
  const std::vector<float> f{1, 0, 3, 6};
  const Distribution1D d = make_distribution1d(f);
  EXPECT_FLOAT_EQ(d.integral, 2.5f);
  float total = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    EXPECT_NEAR(discrete_pmf(d, i), f[i] / 10.0f, 1e-7f) << i;
    total += discrete_pmf(d, i);
  }
  EXPECT_NEAR(total, 1.0f, 1e-6f);
  float pmf = 0;
  EXPECT_EQ(sample_discrete(d, 0.05f, pmf), 0u);
  EXPECT_EQ(sample_discrete(d, 0.1f, pmf), 2u);  // the empty cell 1 is never returned
  EXPECT_EQ(sample_discrete(d, 0.999999f, pmf), 3u);
  EXPECT_NEAR(pmf, 0.6f, 1e-7f);
}

TEST(Distribution, AllZeroFallsBackToUniform) {
  const std::vector<float> f{0, 0, 0, 0};
  const Distribution1D d = make_distribution1d(f);
  for (size_t i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(discrete_pmf(d, i), 0.25f);
  float pdf = 0;
  size_t cell = 0;
  EXPECT_FLOAT_EQ(sample_continuous(d, 0.6f, pdf, cell), 0.6f);
  EXPECT_FLOAT_EQ(pdf, 1.0f);
}

TEST(Distribution, TwoDimensionalHistogramMatchesTheFunction) {
  constexpr size_t nu = 16, nv = 8;
  std::vector<float> f(nu * nv);
  SampleRng gen{12345};
  double sum = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    f[i] = (i % 7 == 3) ? 0.0f : 0.1f + 10 * gen.next() * gen.next();  // dynamic range ~100
    sum += f[i];
  }
  const Distribution2D d = make_distribution2d(f, nu, nv);

  // The density integrates to 1: it is constant on each cell of area 1 / (nu nv).
  double integral = 0;
  for (size_t v = 0; v < nv; ++v)
    for (size_t u = 0; u < nu; ++u)
      integral += pdf(d, {(float(u) + 0.5f) / nu, (float(v) + 0.5f) / nv}) / double(nu * nv);
  EXPECT_NEAR(integral, 1.0, 1e-5);

  constexpr int kSamples = 1000000;
  std::vector<double> count(nu * nv, 0);
  SampleRng rng{777};
  for (int s = 0; s < kSamples; ++s) {
    float p = 0;
    const Vec2 uv = sample_continuous(d, {rng.next(), rng.next()}, p);
    ASSERT_GE(uv.x, 0.0f);
    ASSERT_LT(uv.x, 1.0f);
    ASSERT_GE(uv.y, 0.0f);
    ASSERT_LT(uv.y, 1.0f);
    if (s % 1000 == 0) {
      ASSERT_NEAR(p, pdf(d, uv), 1e-4f * p);
    }
    count[size_t(uv.y * nv) * nu + size_t(uv.x * nu)] += 1;
  }
  double chi2 = 0;
  int dof = -1;
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i] == 0) {
      EXPECT_EQ(count[i], 0) << i;
      continue;
    }
    const double expected = kSamples * f[i] / sum;
    chi2 += (count[i] - expected) * (count[i] - expected) / expected;
    ++dof;
  }
  EXPECT_LT(chi2, dof + 6 * std::sqrt(2.0 * dof)) << "dof " << dof;
}
