// The GI renderers' pixel samples (light/sobol.h): every prefix of 2^k samples of a
// pixel is a (0, 2)-net (one point in each of the 2^k elementary intervals of every shape),
// for several pixels and seeds; different pixels get different points.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "light/sobol.h"

using namespace candela;
using namespace candela::light;

TEST(Sobol, EveryPowerOfTwoPrefixIsA02Net) {
  for (uint64_t seed : {0ull, 7ull})
    for (uint32_t px : {0u, 1u, 517u}) {
      std::vector<Vec2> pts;
      for (uint32_t i = 0; i < 256; ++i) pts.push_back(sobol_pixel_sample(px, 3 * px + 1, i, seed));
      for (uint32_t k = 0; k <= 8; ++k) {
        const uint32_t n = 1u << k;
        for (uint32_t a = 0; a <= k; ++a) {  // intervals of 2^-a by 2^-(k-a)
          std::vector<int> count(n, 0);
          for (uint32_t i = 0; i < n; ++i) {
            const uint32_t cx = uint32_t(pts[i].x * float(1u << a)),
                           cy = uint32_t(pts[i].y * float(1u << (k - a)));
            ++count[cy * (1u << a) + cx];
          }
          for (uint32_t c = 0; c < n; ++c)
            ASSERT_EQ(count[c], 1) << "k " << k << " a " << a << " cell " << c;
        }
      }
      for (const Vec2& p : pts) {
        EXPECT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1) << p.x << " " << p.y;
      }
    }
}

TEST(Sobol, PixelsAndSeedsAreDecorrelated) {
  std::set<std::pair<float, float>> first;
  for (uint32_t x = 0; x < 64; ++x) {
    const Vec2 p = sobol_pixel_sample(x, 0, 0, 1);
    first.insert({p.x, p.y});
  }
  EXPECT_EQ(first.size(), 64u);
  const Vec2 a = sobol_pixel_sample(5, 5, 3, 1), b = sobol_pixel_sample(5, 5, 3, 2);
  EXPECT_TRUE(a.x != b.x || a.y != b.y);
}

// The path sampler: every pair of every power-of-two prefix of a pixel's samples is a
// (0, k, 2)-net (shuffling the index maps a prefix onto an aligned block of Sobol indices), and
// pairs are not copies of each other in a different order of strata.
TEST(Sobol, EveryPathDimensionPairIsStratifiedForEveryPrefix) {
  constexpr uint32_t kPairs = 6, kSamples = 256;
  std::vector<Vec2> pts[kPairs];
  for (uint32_t i = 0; i < kSamples; ++i) {
    PathSampler s = PathSampler::make(7, 11, i, 42);
    for (auto& p : pts) p.push_back(s.next2d());
  }
  for (const auto& pair : pts)
    for (uint32_t k = 0; k <= 8; ++k) {
      const uint32_t n = 1u << k;
      for (uint32_t a = 0; a <= k; ++a) {
        std::vector<int> count(n, 0);
        for (uint32_t i = 0; i < n; ++i)
          ++count[uint32_t(pair[i].y * float(1u << (k - a))) * (1u << a) +
                  uint32_t(pair[i].x * float(1u << a))];
        for (uint32_t c = 0; c < n; ++c) ASSERT_EQ(count[c], 1) << "k " << k << " a " << a;
      }
    }
  // Two pairs' first coordinates as a 2D set: not a diagonal (unrelated sample orders), and
  // about as spread as independent points over 16 x 16 cells (256 points: ~162 cells expected).
  std::set<int> cells;
  bool same_order = true;
  for (uint32_t i = 0; i < kSamples; ++i) {
    cells.insert(int(pts[1][i].x * 16) * 16 + int(pts[2][i].x * 16));
    same_order = same_order && (pts[1][i].x < 0.5f) == (pts[2][i].x < 0.5f);
  }
  EXPECT_FALSE(same_order);
  EXPECT_GT(cells.size(), 130u);
  // Past the stratified pairs the per-sample stream takes over, still in [0, 1).
  PathSampler s = PathSampler::make(1, 2, 3, 4);
  for (uint32_t k = 0; k < kStratifiedPairs + 8; ++k) {
    const Vec2 p = s.next2d();
    ASSERT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1);
  }
  // Bit-identical for the same (pixel, sample, seed), different for another seed.
  EXPECT_EQ(PathSampler::make(3, 4, 5, 6).next2d().x, PathSampler::make(3, 4, 5, 6).next2d().x);
  EXPECT_NE(PathSampler::make(3, 4, 5, 6).next2d().x, PathSampler::make(3, 4, 5, 7).next2d().x);
}
