// Tests of stage 4, homogeneous Sutherland-Hodgman clipping (raster/geometry/clip.h): the
// polygon shapes for each case, vertices on the planes, the w > 0 guarantee of the near plane,
// bit-identical vertices on shared edges, areas, linear varyings and non-finite input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/mat4.h"
#include "raster/geometry/clip.h"
#include "raster/geometry/clip_line.h"
#include "scene/camera.h"

namespace candela::raster {
namespace {

ClipVertex vertex(float x, float y, float z, float w = 1) {
  ClipVertex v{};
  v.pos = {x, y, z, w};
  return v;
}

ClippedPolygon clip(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                    uint8_t planes = kClipAll, int num_varyings = 0) {
  ClippedPolygon p;
  clip_triangle(a, b, c, num_varyings, planes, p);
  return p;
}

bool same_bits(const ClipVertex& a, const ClipVertex& b, int num_varyings) {
  return std::memcmp(&a.pos, &b.pos, sizeof a.pos) == 0 &&
         std::memcmp(a.var, b.var, sizeof(float) * num_varyings) == 0;
}

// Twice the signed area of the polygon after the divide by w, in NDC (x, y).
double ndc_area2(const ClippedPolygon& p) {
  double s = 0;
  for (int i = 0; i < p.count; ++i) {
    const Vec4& a = p.v[i].pos;
    const Vec4& b = p.v[(i + 1) % p.count].pos;
    s += double{a.x} / a.w * (double{b.y} / b.w) - double{b.x} / b.w * (double{a.y} / a.w);
  }
  return s;
}

// Round-off of a clipped vertex relative to its plane: a few float ulps of |w|.
constexpr float kOnPlaneTol = 1e-5f;

void expect_inside_all(const ClippedPolygon& p) {
  for (int i = 0; i < p.count; ++i)
    for (int k = 0; k < 6; ++k)
      EXPECT_GE(clip_distance(p.v[i].pos, k), -kOnPlaneTol * std::fabs(p.v[i].pos.w))
          << "vertex " << i << " plane " << k;
}

TEST(ClipDistance, SignsAndOutcodes) {
  EXPECT_EQ(clip_outcode({0, 0, 0, 1}), 0);
  EXPECT_EQ(clip_outcode({1, -1, 1, 1}), 0);  // on three planes: d == 0 is inside
  EXPECT_EQ(clip_outcode({2, 0, 0, 1}), kClipRight);
  EXPECT_EQ(clip_outcode({-2, 0, 0, 1}), kClipLeft);
  EXPECT_EQ(clip_outcode({0, -2, 0, 1}), kClipBottom);
  EXPECT_EQ(clip_outcode({0, 2, 0, 1}), kClipTop);
  EXPECT_EQ(clip_outcode({0, 0, -2, 1}), kClipNear);
  EXPECT_EQ(clip_outcode({0, 0, 2, 1}), kClipFar);
  EXPECT_EQ(clip_outcode({0, 0, 0, -1}), kClipAll);  // behind the eye
  EXPECT_EQ(clip_distance({0.25f, 0.5f, 0.75f, 1}, 0), 1.25f);
  EXPECT_EQ(clip_distance({0.25f, 0.5f, 0.75f, 1}, 1), 0.75f);
  EXPECT_EQ(clip_distance({0.25f, 0.5f, 0.75f, 1}, 3), 0.5f);
  EXPECT_EQ(clip_distance({0.25f, 0.5f, 0.75f, 1}, 5), 0.25f);
}

TEST(ClipDistance, NanIsOutsideEveryPlane) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(clip_outcode({nan, 0, 0, 1}), kClipAll);
  EXPECT_EQ(clip_outcode({0, 0, 0, nan}), kClipAll);
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(clip_outcode({inf, 0, 0, inf}) & kClipRight, kClipRight);  // inf - inf is NaN
}

TEST(ClipTriangle, FullyInsideIsUnchanged) {
  ClipVertex a = vertex(-0.5f, -0.5f, 0.1f), b = vertex(0.5f, -0.5f, 0.2f),
             c = vertex(0, 0.5f, 0.3f, 2);
  a.var[0] = 1, b.var[0] = 2, c.var[0] = 3;
  const ClippedPolygon p = clip(a, b, c, kClipAll, 1);
  ASSERT_EQ(p.count, 3);
  EXPECT_TRUE(same_bits(p.v[0], a, 1));
  EXPECT_TRUE(same_bits(p.v[1], b, 1));
  EXPECT_TRUE(same_bits(p.v[2], c, 1));
}

TEST(ClipTriangle, OnlySelectedPlanesAreClipped) {
  const ClipVertex a = vertex(0, 0, 0), b = vertex(3, 0, 0), c = vertex(0, 0.5f, 0);
  EXPECT_EQ(clip(a, b, c, kClipLeft | kClipTop).count, 3);  // b is only outside the right plane
  EXPECT_EQ(clip(a, b, c, 0).count, 3);
  EXPECT_EQ(clip(a, b, c, kClipRight).count, 4);
}

TEST(ClipTriangle, OneVertexInsideGivesATriangle) {
  const ClipVertex a = vertex(0.5f, 0, 0), b = vertex(2, 0, 0), c = vertex(2, 0.5f, 0);
  const ClippedPolygon p = clip(a, b, c);
  ASSERT_EQ(p.count, 3);
  EXPECT_TRUE(same_bits(p.v[0], a, 0));
  // t = 0.5 / (0.5 + 1) = 1/3 along a->b and a->c; x is put exactly on the plane.
  EXPECT_EQ(p.v[1].pos.x, 1.0f);
  EXPECT_EQ(p.v[1].pos.y, 0.0f);
  EXPECT_EQ(p.v[2].pos.x, 1.0f);
  EXPECT_NEAR(p.v[2].pos.y, 1.0f / 6, 1e-7);
  EXPECT_GT(ndc_area2(p), 0);  // the input's counter-clockwise winding is kept
}

TEST(ClipTriangle, TwoVerticesInsideGiveAQuad) {
  const ClipVertex a = vertex(0, 0, 0), b = vertex(0.5f, 0, 0), c = vertex(2, 0.5f, 0);
  const ClippedPolygon p = clip(a, b, c);
  ASSERT_EQ(p.count, 4);
  EXPECT_TRUE(same_bits(p.v[0], a, 0));
  EXPECT_TRUE(same_bits(p.v[1], b, 0));
  EXPECT_EQ(p.v[2].pos.x, 1.0f);
  EXPECT_EQ(p.v[3].pos.x, 1.0f);
  EXPECT_GT(ndc_area2(p), 0);
  // Clockwise input stays clockwise.
  EXPECT_LT(ndc_area2(clip(c, b, a)), 0);
}

TEST(ClipTriangle, HugeTriangleNeedsAllSixPlanes) {
  // A triangle far larger than the view volume in the tilted plane z = 0.1 - 0.9x - 0.7y: it
  // crosses every plane, and its cut through the cube touches all six faces.
  const auto at = [](float x, float y) { return vertex(x, y, 0.1f - 0.9f * x - 0.7f * y); };
  const ClipVertex a = at(-20, -20), b = at(40, -20), c = at(-20, 40);
  for (const ClipVertex* v : {&a, &b, &c}) EXPECT_NE(clip_outcode(v->pos), 0);
  const ClippedPolygon p = clip(a, b, c);
  ASSERT_GE(p.count, 6);
  ASSERT_LE(p.count, kMaxClippedVertices);
  expect_inside_all(p);
  uint8_t touched = 0;
  for (int i = 0; i < p.count; ++i) {
    bool on_some_plane = false;
    for (int k = 0; k < 6; ++k)
      if (std::fabs(clip_distance(p.v[i].pos, k)) <= kOnPlaneTol) {
        touched |= static_cast<uint8_t>(1u << k);
        on_some_plane = true;
      }
    EXPECT_TRUE(on_some_plane) << "vertex " << i;
    // Still in the triangle's plane.
    const Vec4& q = p.v[i].pos;
    EXPECT_NEAR(q.z, 0.1f - 0.9f * q.x - 0.7f * q.y, 1e-5);
  }
  EXPECT_EQ(touched, kClipAll);
  EXPECT_GT(ndc_area2(p), 0);
}

TEST(ClipTriangle, DegenerateResultsAreEmpty) {
  // Entirely outside one plane.
  EXPECT_EQ(clip(vertex(2, 0, 0), vertex(3, 0, 0), vertex(2, 1, 0)).count, 0);
  // Touching the volume in a single vertex (d == 0 is inside, but one point is no polygon).
  EXPECT_EQ(clip(vertex(1, 0, 0), vertex(2, -0.5f, 0), vertex(2, 0.5f, 0)).count, 0);
  // Touching it along an edge keeps the two vertices on the plane only: no polygon either.
  EXPECT_EQ(clip(vertex(1, -0.5f, 0), vertex(2, 0, 0), vertex(1, 0.5f, 0)).count, 0);
}

TEST(ClipTriangle, NonFiniteVertexIsRejected) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const ClipVertex a = vertex(0, 0, 0), b = vertex(0.5f, 0, 0);
  EXPECT_EQ(clip_outcode(vertex(nan, 0, 0).pos), kClipAll);
  EXPECT_EQ(clip(a, b, vertex(nan, 0, 0)).count, 0);
  EXPECT_EQ(clip(a, b, vertex(0, 0, 0, nan)).count, 0);
  EXPECT_EQ(clip(vertex(0, inf, 0), a, b).count, 0);
}

TEST(ClipTriangle, AreaMatchesAnalyticArea) {
  // Right triangle with legs 1.5 cut by x <= 1 and y <= 1: 1.5^2/2 - 2 * 0.5^2/2 = 0.875.
  // The same triangle with all coordinates scaled by w = 2 has the same NDC area.
  for (const float w : {1.0f, 2.0f, 0.25f}) {
    const ClippedPolygon p =
        clip(vertex(0, 0, 0, w), vertex(1.5f * w, 0, 0, w), vertex(0, 1.5f * w, 0, w));
    ASSERT_EQ(p.count, 5) << "w " << w;
    EXPECT_NEAR(ndc_area2(p) / 2, 0.875, 1e-6) << "w " << w;
  }
  // The unit square [0, 1]^2 cut out of a triangle that contains it.
  const ClippedPolygon sq = clip(vertex(0, 0, 0), vertex(3, 0, 0), vertex(0, 3, 0));
  ASSERT_EQ(sq.count, 4);
  EXPECT_NEAR(ndc_area2(sq) / 2, 1.0, 1e-6);
}

TEST(ClipTriangle, VaryingsInterpolateLinearlyInClipSpace) {
  // Varyings that are affine functions of the clip position stay so at every new vertex.
  const auto f0 = [](const Vec4& p) { return 2 * p.x + 3 * p.y - p.z + 0.5f * p.w; };
  const auto f1 = [](const Vec4& p) { return -p.x + 0.25f * p.z + 1.5f * p.w; };
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-3, 3), uw(0.2f, 3);
  int clipped = 0;
  for (int trial = 0; trial < 500; ++trial) {
    ClipVertex v[3];
    for (ClipVertex& x : v) {
      x = vertex(u(rng), u(rng), u(rng), uw(rng));
      x.var[0] = f0(x.pos);
      x.var[1] = f1(x.pos);
    }
    const ClippedPolygon p = clip(v[0], v[1], v[2], kClipAll, 2);
    clipped += p.count > 3;
    for (int i = 0; i < p.count; ++i) {
      EXPECT_NEAR(p.v[i].var[0], f0(p.v[i].pos), 1e-4) << "trial " << trial;
      EXPECT_NEAR(p.v[i].var[1], f1(p.v[i].pos), 1e-4) << "trial " << trial;
    }
    expect_inside_all(p);
  }
  EXPECT_GT(clipped, 50);  // the property was exercised
}

TEST(ClipTriangle, CrossingTheEyePlaneComesOutWithPositiveW) {
  constexpr float kNear = 0.5f;
  const Mat4 proj = scene::perspective(90, 1.5f, kNear, 10);
  const auto to_clip = [&](Vec3 p) {
    const Vec4 q = proj * Vec4{p.x, p.y, p.z, 1};
    return vertex(q.x, q.y, q.z, q.w);
  };
  // One vertex behind the eye (w < 0), one beside it (w == 0), two in front.
  const ClipVertex behind = to_clip({0.2f, 0.1f, 1}), beside = to_clip({0.3f, 0, 0});
  const ClipVertex front1 = to_clip({-1, -0.5f, -3}), front2 = to_clip({1, -0.5f, -4});
  ASSERT_LT(behind.pos.w, 0);
  ASSERT_EQ(beside.pos.w, 0);
  for (const ClippedPolygon& p :
       {clip(behind, front1, front2), clip(front1, beside, front2), clip(behind, beside, front1)}) {
    ASSERT_GE(p.count, 3);
    for (int i = 0; i < p.count; ++i) {
      // w + z >= 0 means w >= near; near-plane vertices sit there up to round-off.
      EXPECT_GE(p.v[i].pos.w, kNear * (1 - 1e-5f)) << "vertex " << i;
      EXPECT_GE(clip_distance(p.v[i].pos, 4), 0) << "vertex " << i;  // exactly on or inside
    }
    expect_inside_all(p);
  }
}

TEST(ClipTriangle, NearPlaneImpliesWAtLeastNear) {
  // For a perspective projection, w + z = 2f/(f-n) * (-z_view - n): w + z >= 0 iff w >= near.
  constexpr float kNear = 0.1f, kFar = 100;
  const Mat4 proj = scene::perspective(60, 1.5f, kNear, kFar);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-5, 5), uz(-1, 0.5f);
  for (int i = 0; i < 20000; ++i) {
    const Vec4 p = proj * Vec4{u(rng), u(rng), uz(rng), 1};
    if (clip_distance(p, 4) >= 0) {
      EXPECT_GE(p.w, kNear * (1 - 1e-5f)) << i;
    }
    if (p.w >= kNear * (1 + 1e-5f)) {
      EXPECT_GE(clip_distance(p, 4), 0) << i;
    }
  }
}

// Vertices whose var[0] is exactly 0 lie on edge AC: A and C carry 0, the other vertex 1, and
// only a lerp between two zeros gives an exact zero.
std::vector<ClipVertex> on_edge_ac(const ClippedPolygon& p) {
  std::vector<ClipVertex> r;
  for (int i = 0; i < p.count; ++i)
    if (p.v[i].var[0] == 0) r.push_back(p.v[i]);
  return r;
}

bool same_set(const std::vector<ClipVertex>& a, const std::vector<ClipVertex>& b) {
  if (a.size() != b.size()) return false;
  for (const ClipVertex& x : a) {
    bool found = false;
    for (const ClipVertex& y : b) found = found || same_bits(x, y, 2);
    if (!found) return false;
  }
  return true;
}

TEST(ClipTriangle, SharedEdgeGivesBitIdenticalVertices) {
  // Square ABCD split along its diagonal AC, which leaves through the right plane.
  ClipVertex a = vertex(-0.5f, -0.7f, 0.1f), b = vertex(1.7f, -0.6f, 0.2f),
             c = vertex(1.9f, 0.6f, -0.3f), d = vertex(-0.4f, 0.8f, 0.05f);
  a.var[1] = 0.3f, b.var[1] = 0.7f, c.var[1] = 0.9f, d.var[1] = 0.1f;
  b.var[0] = d.var[0] = 1;
  const auto abc = on_edge_ac(clip(a, b, c, kClipAll, 2));
  const auto acd = on_edge_ac(clip(a, c, d, kClipAll, 2));
  ASSERT_EQ(abc.size(), 2u);  // A and the crossing
  EXPECT_TRUE(same_set(abc, acd));
  // Reversed winding traverses AC the other way round.
  EXPECT_TRUE(same_set(abc, on_edge_ac(clip(c, b, a, kClipAll, 2))));
  EXPECT_TRUE(same_set(abc, on_edge_ac(clip(d, c, a, kClipAll, 2))));
}

TEST(ClipTriangle, SharedEdgeBitIdentityRandom) {
  // Random pairs of triangles sharing edge AC, with w of either sign, against all six planes
  // and against each mask, in both windings.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> u(-3, 3), uw(-1, 3);
  int crossings = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    ClipVertex v[4];
    for (ClipVertex& x : v) {
      x = vertex(u(rng), u(rng), u(rng), uw(rng));
      x.var[1] = u(rng);
    }
    v[1].var[0] = v[3].var[0] = 1;
    const uint8_t planes = (trial % 2 == 0) ? kClipAll : static_cast<uint8_t>(rng() & kClipAll);
    const auto abc = on_edge_ac(clip(v[0], v[1], v[2], planes, 2));
    const auto acd = on_edge_ac(clip(v[0], v[2], v[3], planes, 2));
    const auto cba = on_edge_ac(clip(v[2], v[1], v[0], planes, 2));
    // One polygon may lose AC entirely only if it is empty.
    if (!abc.empty() && !acd.empty()) {
      EXPECT_TRUE(same_set(abc, acd)) << "trial " << trial;
      crossings += !same_bits(abc[0], v[0], 2) || abc.size() > 1;
    }
    EXPECT_TRUE(same_set(abc, cba)) << "trial " << trial;
  }
  EXPECT_GT(crossings, 300);
}

TEST(ClipTriangle, OutputStaysWithinNineVertices) {
  // Random triangles much larger than the view volume, many nearly in a clip plane, where
  // round-off is most likely to break convexity.
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> u(-50, 50), tiny(-1e-6f, 1e-6f);
  for (int trial = 0; trial < 20000; ++trial) {
    ClipVertex v[3];
    const int plane = trial % 7;  // 6: generic
    for (ClipVertex& x : v) {
      x = vertex(u(rng), u(rng), u(rng), 1);
      if (plane < 6) {
        float& c = (plane / 2 == 0) ? x.pos.x : (plane / 2 == 1) ? x.pos.y : x.pos.z;
        c = ((plane % 2 == 0) ? -1.0f : 1.0f) + tiny(rng);
      }
    }
    const ClippedPolygon p = clip(v[0], v[1], v[2]);
    ASSERT_LE(p.count, kMaxFrustumClippedVertices);
    ASSERT_NE(p.count, 1);
    ASSERT_NE(p.count, 2);
  }
}

// Additional planes (glClipPlane's, in clip space): clipped by the same pass as the frustum's.

ClippedPolygon clip_user(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                         const UserClipPlanes& user, uint8_t frustum = 0, int num_varyings = 2) {
  ClippedPolygon p;
  const uint8_t mask = user_clip_outcode(user, a.pos) | user_clip_outcode(user, b.pos) |
                       user_clip_outcode(user, c.pos);
  clip_triangle(a, b, c, num_varyings, frustum, user, mask, p);
  return p;
}

TEST(ClipUserPlanes, AUserPlaneEqualToAFrustumPlaneCutsAlike) {
  // w - x >= 0 written as the additional plane (-1, 0, 0, 1): the same vertices, except that
  // the frustum's crossing is snapped onto x = w exactly and the user plane's is not.
  UserClipPlanes right;
  right.count = 1;
  right.plane[0] = {-1, 0, 0, 1};
  const ClipVertex a = vertex(-0.5f, -0.5f, 0), b = vertex(2.5f, 0.1f, 0.3f),
                   c = vertex(0.2f, 0.9f, -0.2f, 1.5f);
  const ClippedPolygon f = clip(a, b, c, kClipRight, 0);
  const ClippedPolygon u = clip_user(a, b, c, right, 0, 0);
  ASSERT_EQ(f.count, 4);
  ASSERT_EQ(u.count, f.count);
  for (int i = 0; i < f.count; ++i)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(u.v[i].pos[k], f.v[i].pos[k], 1e-6f) << i << " " << k;
  EXPECT_GT(ndc_area2(u), 0);  // the winding kept
}

TEST(ClipUserPlanes, SharedEdgeGivesBitIdenticalVerticesRandom) {
  // Pairs of triangles sharing edge AC, cut by 1 to 8 random planes (and the frustum in half
  // of the trials), in both windings: the vertices on AC are the same bits in each polygon,
  // so neighbours meet without a crack or an overlap.
  std::mt19937 rng(77);
  std::uniform_real_distribution<float> u(-3, 3), uw(0.2f, 3), un(-1, 1);
  int crossings = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    ClipVertex v[4];
    for (ClipVertex& x : v) {
      x = vertex(u(rng), u(rng), u(rng), uw(rng));
      x.var[1] = u(rng);
    }
    v[1].var[0] = v[3].var[0] = 1;
    UserClipPlanes user;
    user.count = 1 + trial % kMaxUserClipPlanes;
    for (int k = 0; k < user.count; ++k) user.plane[k] = {un(rng), un(rng), un(rng), un(rng) * 2};
    const uint8_t frustum = trial % 2 == 0 ? kClipAll : 0;
    const ClippedPolygon p_abc = clip_user(v[0], v[1], v[2], user, frustum);
    const auto abc = on_edge_ac(p_abc);
    const auto acd = on_edge_ac(clip_user(v[0], v[2], v[3], user, frustum));
    const auto cba = on_edge_ac(clip_user(v[2], v[1], v[0], user, frustum));
    if (!abc.empty() && !acd.empty()) {
      EXPECT_TRUE(same_set(abc, acd)) << "trial " << trial;
      crossings += !same_bits(abc[0], v[0], 2) || abc.size() > 1;
    }
    EXPECT_TRUE(same_set(abc, cba)) << "trial " << trial;
    // Every vertex kept lies inside every plane up to rounding.
    for (int i = 0; i < p_abc.count; ++i)
      for (int k = 0; k < user.count; ++k) {
        const Vec4& q = user.plane[k];
        const Vec4& x = p_abc.v[i].pos;
        const double scale = std::fabs(q.x * x.x) + std::fabs(q.y * x.y) + std::fabs(q.z * x.z) +
                             std::fabs(q.w * x.w);
        EXPECT_GE(user_clip_distance(q, x), -1e-6 * scale) << trial << " " << i << " " << k;
      }
    ASSERT_LE(p_abc.count, kMaxClippedVertices);
  }
  EXPECT_GT(crossings, 300);
}

TEST(ClipUserPlanes, EightPlanesAndTheFrustumStayWithinTheBound) {
  // A triangle much larger than the view volume, cut by the frustum and by eight planes
  // tangent to a circle inside it: the regular octagon is left, within 3 + 6 + 8.
  UserClipPlanes user;
  user.count = kMaxUserClipPlanes;
  for (int k = 0; k < user.count; ++k) {
    const float a = 0.3f + 6.2831853f * float(k) / float(user.count);
    user.plane[k] = {-std::cos(a), -std::sin(a), 0, 0.8f};  // keep x cos + y sin <= 0.8 w
  }
  const ClippedPolygon p =
      clip_user(vertex(-30, -30, 0), vertex(30, -30, 0), vertex(0, 40, 0), user, kClipAll, 0);
  EXPECT_EQ(p.count, 8);  // the octagon (the frustum's square lies around it)
  EXPECT_LE(p.count, kMaxClippedVertices);
  EXPECT_GT(ndc_area2(p), 0);
  // Everything outside one plane: nothing left.
  UserClipPlanes none;
  none.count = 1;
  none.plane[0] = {0, 0, 0, -1};
  EXPECT_EQ(clip_user(vertex(0, 0, 0), vertex(0.5f, 0, 0), vertex(0, 0.5f, 0), none).count, 0);
}

TEST(ClipUserPlanes, LinesAreCutAtThePlane) {
  UserClipPlanes user;
  user.count = 2;
  user.plane[0] = {1, 0, 0, 0};        // x >= 0
  user.plane[1] = {0, -1, 0, 0.5f};    // y <= 0.5 w
  Vec4 a{-1, 0, 0, 1}, b{1, 0, 0, 1};  // crosses x = 0 at its middle
  ASSERT_TRUE(clip_line_user_planes(user, a, b));
  EXPECT_FLOAT_EQ(a.x, 0);
  EXPECT_EQ(b, (Vec4{1, 0, 0, 1}));         // inside: bit-identical
  Vec4 c{0.2f, 1, 0, 1}, d{0.4f, 2, 0, 1};  // above y = 0.5: gone
  EXPECT_FALSE(clip_line_user_planes(user, c, d));
  Vec4 e{0.1f, 0, 0, 1}, f{0.1f, 1, 0, 1};
  ASSERT_TRUE(clip_line_user_planes(user, e, f));
  EXPECT_FLOAT_EQ(f.y, 0.5f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Vec4 g{nan, 0, 0, 1}, h{0.1f, 0, 0, 1};
  EXPECT_FALSE(clip_line_user_planes(user, g, h));
}

}  // namespace
}  // namespace candela::raster
