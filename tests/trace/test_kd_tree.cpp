// The SAH kd-tree (kd_tree.h): 8-byte nodes; the same (t, triangle) as the BVH and brute force
// on rays that lie exactly in its split planes and on rays through shared edges and vertices;
// any hit agrees with the nearest hit (none before it, one just past it); empty and
// one-triangle meshes; depth and reference bounds; every triangle reachable from a leaf whose
// cell its box meets. (Random rays on the torus and the bunny: test_accel.cpp.)
#include <gtest/gtest.h>

#include <random>

#include "parallel/parallel_for.h"
#include "scene/shapes.h"
#include "trace/accel/mesh_accel.h"

using namespace candela;
using namespace candela::trace;

Vec3 random_unit(std::mt19937& rng);  // test_util.cpp

namespace {

// A floor of unit quads, cubes standing on it and overlapping each other, and a torus through
// them: axis-aligned faces (planar triangles lying in split planes), shared edges and vertices
// at integer coordinates, and straddling triangles that are clipped.
scene::Mesh test_mesh() {
  scene::Mesh m = scene::make_plane(8, 8, 8);
  const auto add = [&](const scene::Mesh& part, Vec3 offset) {
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    for (Vec3 p : part.positions) m.positions.push_back(p + offset);
    for (uint32_t i : part.indices) m.indices.push_back(base + i);
  };
  add(scene::make_cube(2), {1, 1, 1});
  add(scene::make_cube(2), {2, 1, 2});
  add(scene::make_cube(1), {-2, 0.5f, -2});
  add(scene::make_torus(1.5f, 0.25f, 24, 12), {0, 1, 0});
  return m;
}

struct Answer {
  bool found;
  float t;
  uint32_t triangle;
};

Answer nearest(const MeshAccel& m, Vec3 o, Vec3 d) {
  MeshHit h;
  const bool f = intersect_mesh(m, make_mesh_ray(o, d), h);
  return {f, f ? h.tri.t : kInfinity, f ? h.triangle : kNoHit};
}

// The kd-tree's and the BVH's nearest hits are brute force's (t and triangle; these rays hit
// shared edges and vertices, where several triangles tie at one t, and visiting them out of
// index order must not change the answer: mesh_accel.h, tie_bound), and the kd-tree's any hits
// are brute force's at the nearest hit, just before and past it and to infinity. Returns whether
// the ray hit.
bool expect_agree(const MeshAccel& kd, const MeshAccel& bvh, const MeshAccel& none, Vec3 o, Vec3 d,
                  const char* what, size_t i) {
  const Answer k = nearest(kd, o, d), b = nearest(bvh, o, d), n = nearest(none, o, d);
  EXPECT_EQ(k.found, n.found) << what << " ray " << i;
  EXPECT_EQ(b.found, n.found) << what << " ray " << i;
  EXPECT_EQ(k.t, n.t) << what << " ray " << i;
  EXPECT_EQ(b.t, n.t) << what << " ray " << i;
  EXPECT_EQ(b.triangle, n.triangle) << what << " ray " << i;
  EXPECT_EQ(k.triangle, n.triangle) << what << " ray " << i;
  const MeshRay r = make_mesh_ray(o, d);
  EXPECT_EQ(occluded_mesh(kd, r, kInfinity), n.found) << what << " ray " << i;
  // The any-hit bound is compared in the test's scaled form (t * det), not with the rounded t:
  // at and just past the nearest hit the answer is brute force's, not a rule of thumb.
  if (n.found) {
    for (float t_max : {n.t, next_float_up(n.t), n.t * 0.999f, n.t * 1.001f})
      EXPECT_EQ(occluded_mesh(kd, r, t_max), occluded_mesh(none, r, t_max))
          << what << " ray " << i << " t_max " << t_max;
  }
  return n.found;
}

// Calls leaf(cell, items, count) for every leaf and returns the interior nodes (axis, split).
template <class Leaf>
std::vector<std::pair<int, float>> walk_cells(const KdTree& t, Leaf&& leaf) {
  std::vector<std::pair<int, float>> splits;
  std::vector<std::pair<uint32_t, Bounds3>> stack{{0, t.bounds}};
  while (!stack.empty()) {
    const auto [i, cell] = stack.back();
    stack.pop_back();
    const KdNode& n = t.nodes[i];
    if (n.leaf()) {
      leaf(cell, t.items.data() + n.word, n.payload());
      continue;
    }
    splits.emplace_back(n.axis(), n.split());
    Bounds3 l = cell, r = cell;
    l.hi[n.axis()] = r.lo[n.axis()] = n.split();
    stack.push_back({n.payload(), l});
    stack.push_back({n.payload() + 1, r});
  }
  return splits;
}

}  // namespace

TEST(KdTree, NodesAreEightBytesInWaldsLayout) {
  EXPECT_EQ(sizeof(KdNode), 8u);
  parallel::Executor ex(1);
  const MeshAccel kd = build_mesh_accel(test_mesh(), AccelKind::Kd, ex);
  ASSERT_GT(kd.kd.nodes.size(), 1u);
  const KdNode& root = kd.kd.nodes[0];
  EXPECT_FALSE(root.leaf());
  EXPECT_LT(root.axis(), 3);
  EXPECT_GT(root.split(), kd.bounds.lo[root.axis()]);
  EXPECT_LT(root.split(), kd.bounds.hi[root.axis()]);
  EXPECT_EQ(kd.build.nodes, kd.kd.nodes.size());
  EXPECT_EQ(2 * kd.kd.stats.leaves - 1, kd.kd.stats.nodes);  // a full binary tree
}

TEST(KdTree, RaysInSplitPlanesAndThroughEdgesAndVerticesAgreeWithBruteForceAndBvh) {
  const scene::Mesh mesh = test_mesh();
  parallel::Executor ex(1);
  const MeshAccel kd = build_mesh_accel(mesh, AccelKind::Kd, ex);
  const MeshAccel bvh = build_mesh_accel(mesh, AccelKind::Bvh, ex);
  const MeshAccel none = build_mesh_accel(mesh, AccelKind::None, ex);
  const Bounds3 b = kd.bounds;
  const Vec3 c = b.center(), e = b.diagonal();
  // Rays lying in each split plane (d[a] = 0, o[a] the split), along the plane's two other axes
  // and diagonally, from outside the box and from inside it.
  const auto splits = walk_cells(kd.kd, [](const Bounds3&, const uint32_t*, uint32_t) {});
  ASSERT_GT(splits.size(), 20u);
  size_t in_plane = 0, in_plane_hits = 0;
  for (const auto& [a, p] : splits) {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (int k = 0; k < 6; ++k) {
      Vec3 o = c, d{0, 0, 0};
      o[a] = p;
      o[v] = b.lo[v] + e[v] * (0.1f + 0.16f * k);
      o[u] = k % 2 ? b.lo[u] - 1 : c[u];
      d[u] = 1;
      if (k >= 4) d[v] = k == 4 ? 0.5f : -0.5f;
      in_plane_hits += expect_agree(kd, bvh, none, o, d, "in plane", in_plane++);
      d[u] = -1;
      in_plane_hits += expect_agree(kd, bvh, none, o, d, "in plane", in_plane++);
    }
  }
  EXPECT_GT(in_plane_hits, in_plane / 4);
  // Rays aimed exactly at vertices (shared by several triangles), edge midpoints and along the
  // floor's grid lines.
  std::mt19937 rng(7);
  size_t n = 0;
  for (size_t t = 0; t < mesh.triangle_count(); t += 3) {
    const Vec3 p0 = mesh.positions[mesh.indices[3 * t]],
               p1 = mesh.positions[mesh.indices[3 * t + 1]];
    for (const Vec3 target : {p0, (p0 + p1) * 0.5f}) {
      const Vec3 o = target + random_unit(rng) * 3.0f;
      expect_agree(kd, bvh, none, o, normalize(target - o), "vertex", n++);
    }
  }
  for (int x = -4; x <= 4; ++x)
    for (int z = -4; z <= 4; ++z) {
      const Vec3 o{float(x), 5, float(z)};
      expect_agree(kd, bvh, none, o, {0, -1, 0}, "grid line", n++);
      expect_agree(kd, bvh, none, {float(x), 0, -6}, {0, 0, 1}, "in floor", n++);
    }
}

TEST(KdTree, AnyHitAgreesWithNearestHitOnRandomRays) {
  const scene::Mesh mesh = test_mesh();
  parallel::Executor ex(1);
  const MeshAccel kd = build_mesh_accel(mesh, AccelKind::Kd, ex);
  const MeshAccel bvh = build_mesh_accel(mesh, AccelKind::Bvh, ex);
  const MeshAccel none = build_mesh_accel(mesh, AccelKind::None, ex);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1, 1);
  const Vec3 c = kd.bounds.center(), e = kd.bounds.diagonal() * 0.6f;
  size_t hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 o = c + Vec3{u(rng) * e.x, u(rng) * e.y, u(rng) * e.z};
    hits += expect_agree(kd, bvh, none, o, random_unit(rng), "random", size_t(i));
  }
  EXPECT_GT(hits, 1000u);
}

TEST(KdTree, EmptyAndOneTriangleMeshes) {
  parallel::Executor ex(1);
  const MeshAccel empty = build_mesh_accel(scene::Mesh{}, AccelKind::Kd, ex);
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_TRUE(empty.kd.nodes.empty());
  MeshHit h;
  EXPECT_FALSE(intersect_mesh(empty, make_mesh_ray({0, 0, 1}, {0, 0, -1}), h));
  EXPECT_FALSE(occluded_mesh(empty, make_mesh_ray({0, 0, 1}, {0, 0, -1}), kInfinity));

  scene::Mesh one;
  one.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  one.indices = {0, 1, 2};
  const MeshAccel kd = build_mesh_accel(one, AccelKind::Kd, ex);
  const MeshAccel bvh = build_mesh_accel(one, AccelKind::Bvh, ex);
  const MeshAccel none = build_mesh_accel(one, AccelKind::None, ex);
  ASSERT_EQ(kd.kd.nodes.size(), 1u);
  EXPECT_TRUE(kd.kd.nodes[0].leaf());
  EXPECT_EQ(kd.kd.nodes[0].payload(), 1u);
  size_t hits = 0, i = 0;
  // Through the inside, the edges and the corners, and in the triangle's plane.
  for (float x : {-0.5f, 0.0f, 0.25f, 0.5f, 1.0f, 1.5f})
    for (float y : {-0.5f, 0.0f, 0.25f, 0.5f, 1.0f}) {
      hits += expect_agree(kd, bvh, none, {x, y, 1}, {0, 0, -1}, "one", i++);
      expect_agree(kd, bvh, none, {x, y, 0}, {1, 0, 0}, "one, in plane", i++);
    }
  EXPECT_GT(hits, 6u);
}

TEST(KdTree, DepthAndReferencesAreBoundedAndEveryTriangleIsInALeafItsBoxMeets) {
  const scene::Mesh mesh = test_mesh();
  parallel::Executor ex(1);
  const MeshAccel kd = build_mesh_accel(mesh, AccelKind::Kd, ex);
  const KdBuildStats& st = kd.kd.stats;
  EXPECT_LE(st.max_depth, size_t(kd_depth_limit(kd.size())));
  EXPECT_EQ(kd_depth_limit(1 << 20), 34);  // 8 + 1.3 * 20
  EXPECT_LE(st.references, kKdMaxReferences * kd.size());
  EXPECT_GT(st.clipped, 0u);
  EXPECT_GT(st.empty_leaves, 0u);  // the empty-space bonus cut off empty cells
  std::vector<int> seen(kd.size(), 0);
  walk_cells(kd.kd, [&](const Bounds3& cell, const uint32_t* items, uint32_t count) {
    for (uint32_t k = 0; k < count; ++k) {
      ++seen[items[k]];
      Bounds3 box;
      for (int j = 0; j < 3; ++j) box.extend(kd.vertex(items[k], j));
      for (int a = 0; a < 3; ++a) {
        ASSERT_LE(box.lo[a], cell.hi[a]) << "triangle " << items[k];
        ASSERT_GE(box.hi[a], cell.lo[a]) << "triangle " << items[k];
      }
    }
  });
  for (size_t t = 0; t < seen.size(); ++t) EXPECT_GT(seen[t], 0) << "triangle " << t;
}

TEST(KdTree, ManyIdenticalTrianglesMakeOneLeafAndTiesGoToTheSmallestIndex) {
  scene::Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (int i = 0; i < 500; ++i) m.indices.insert(m.indices.end(), {0, 1, 2});
  parallel::Executor ex(1);
  const MeshAccel kd = build_mesh_accel(m, AccelKind::Kd, ex);
  EXPECT_EQ(kd.kd.nodes.size(), 1u);  // no plane separates them: splitting never pays
  MeshHit h;
  ASSERT_TRUE(intersect_mesh(kd, make_mesh_ray({0.2f, 0.2f, 1}, {0, 0, -1}), h));
  EXPECT_EQ(h.triangle, 0u);
}
