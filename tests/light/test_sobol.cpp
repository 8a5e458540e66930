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
