// Vector rules of core/vec.h: the orthonormal basis is orthonormal and right-handed for every
// unit normal, including the poles where the construction switches sign.
#include <gtest/gtest.h>

#include <random>

#include "core/vec.h"

using namespace candela;

TEST(Vec, OrthonormalBasisIsOrthonormalAndRightHanded) {
  std::mt19937 rng(7);
  std::normal_distribution<float> g;
  std::vector<Vec3> normals{{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}, {0, 1e-7f, -1}};
  for (int i = 0; i < 1000; ++i) normals.push_back(normalize(Vec3{g(rng), g(rng), g(rng)}));
  for (Vec3 n : normals) {
    Vec3 t, b;
    orthonormal_basis(n, t, b);
    EXPECT_NEAR(length(t), 1, 1e-5f);
    EXPECT_NEAR(length(b), 1, 1e-5f);
    EXPECT_NEAR(dot(t, n), 0, 1e-5f);
    EXPECT_NEAR(dot(b, n), 0, 1e-5f);
    EXPECT_NEAR(dot(t, b), 0, 1e-5f);
    const Vec3 c = cross(t, b);  // right-handed: t x b = n
    EXPECT_NEAR(c.x, n.x, 1e-5f);
    EXPECT_NEAR(c.y, n.y, 1e-5f);
    EXPECT_NEAR(c.z, n.z, 1e-5f);
  }
}

TEST(Vec, PiIsTheNearestFloat) {
  EXPECT_EQ(kPi, static_cast<float>(std::numbers::pi));
}
