// The active edge list's sort (draw2d/coverage_fill.h, sort_crossings): the same order as a
// stable sort by x (so the fill's pictures do not change) whether the list is nearly sorted (the
// usual case, insertion) or shuffled (a zigzag path whose edges all cross, where insertion alone
// would be quadratic and the merge sort takes over).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "draw2d/coverage_fill.h"

namespace candela::draw2d {
namespace {

using Crossing = CoverageScratch::Crossing;

std::vector<Crossing> stable_sorted(std::vector<Crossing> v) {
  std::stable_sort(v.begin(), v.end(),
                   [](const Crossing& a, const Crossing& b) { return a.x < b.x; });
  return v;
}

void expect_same(const std::vector<Crossing>& a, const std::vector<Crossing>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x, b[i].x) << i;
    ASSERT_EQ(a[i].edge, b[i].edge) << i;  // ties keep their order
  }
}

TEST(Draw2dCoverageSort, EqualsAStableSortForNearlySortedAndShuffledLists) {
  std::mt19937 rng(7);
  for (size_t n : {0u, 1u, 2u, 17u, 1000u, 100000u}) {
    // Nearly sorted: a few neighbours swapped; many ties (x on a coarse grid).
    std::vector<Crossing> near;
    for (size_t i = 0; i < n; ++i) near.push_back({double(i / 3), i % 2 ? 1 : -1, uint32_t(i)});
    for (size_t k = 0; k + 1 < n; k += 97) std::swap(near[k], near[k + 1]);
    // Shuffled: the order a zigzag's edges reach after they all cross, with ties.
    std::vector<Crossing> shuffled = near;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    for (auto* v : {&near, &shuffled}) {
      const std::vector<Crossing> want = stable_sorted(*v);
      sort_crossings(*v);
      expect_same(*v, want);
    }
  }
}

TEST(Draw2dCoverageSort, ReversedListIsSortedToo) {
  std::vector<Crossing> v;
  for (uint32_t i = 0; i < 50000; ++i) v.push_back({-double(i), 1, i});
  const std::vector<Crossing> want = stable_sorted(v);
  sort_crossings(v);
  expect_same(v, want);
}

}  // namespace
}  // namespace candela::draw2d
