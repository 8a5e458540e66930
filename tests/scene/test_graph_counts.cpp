// Counting the scene graph's expansion without expanding it (scene::count_instances) and
// flattening graphs whose expansion explodes: counts exact for a DAG however many paths it has
// (saturating at 2^64), flatten stopping at kMaxInstances instead of walking 2^60 paths, subtrees
// without meshes skipped, cycles and missing children cut as before.
#include <gtest/gtest.h>

#include "scene/scene.h"
#include "scene/shapes.h"

namespace candela::scene {
namespace {

// `levels` nodes, each naming the next `fan` times; the last draws a cube of 12 triangles.
Scene dag(int levels, int fan) {
  Scene s;
  s.meshes.push_back(make_cube(1));
  s.materials.push_back({});
  for (int i = 0; i < levels; ++i) {
    Node n;
    n.local = translate({0.5f, 0, 0});
    if (i + 1 < levels)
      n.children.assign(size_t(fan), NodeId(i + 1));
    else
      n.mesh = 0;
    s.nodes.push_back(n);
  }
  s.roots = {0};
  return s;
}

TEST(GraphCounts, ExactForADagWithoutExpandingIt) {
  const GraphCounts c = count_instances(dag(21, 2));  // 2^20 paths
  EXPECT_EQ(c.instances, uint64_t{1} << 20);
  EXPECT_EQ(c.triangles, uint64_t{12} << 20);
  EXPECT_FALSE(c.cyclic);
  const GraphCounts big = count_instances(dag(61, 2));  // 2^60, counted in 61 steps
  EXPECT_EQ(big.instances, uint64_t{1} << 60);
  EXPECT_EQ(big.triangles, uint64_t{12} << 60);
  EXPECT_EQ(count_instances(dag(63, 2)).triangles, UINT64_MAX);  // 12 * 2^62 saturates
  EXPECT_EQ(count_instances(dag(70, 3)).instances, UINT64_MAX);
}

TEST(GraphCounts, AgreesWithFlattenOnSmallGraphs) {
  for (int fan : {1, 2, 3})
    for (int levels : {1, 2, 5, 8}) {
      const Scene s = dag(levels, fan);
      EXPECT_EQ(count_instances(s).instances, flatten(s).instances.size()) << levels << "x" << fan;
    }
  Scene shared = dag(3, 2);
  shared.roots = {0, 0, 1};  // a root named twice, and an inner node as a root
  EXPECT_EQ(count_instances(shared).instances, 4u + 4u + 2u);
  EXPECT_EQ(flatten(shared).instances.size(), 10u);
}

TEST(GraphCounts, FlattenStopsAtItsCapInsteadOfWalkingEveryPath) {
  // 2^60 paths: flatten produces kMaxInstances of them and counts the rest as dropped.
  const FlattenResult r = flatten(dag(61, 2));
  EXPECT_EQ(r.instances.size(), kMaxInstances);
  EXPECT_EQ(r.instances_dropped, (size_t{1} << 60) - kMaxInstances);
}

TEST(GraphCounts, MeshlessSubtreesAreNotWalked) {
  // 2^60 paths that all end in a node without a mesh, beside one cube.
  Scene s = dag(61, 2);
  s.nodes.back().mesh = kNone;
  s.nodes.push_back({"cube", Mat4::identity(), 0, kNone, {}});
  s.roots = {0, NodeId(s.nodes.size() - 1)};
  EXPECT_EQ(count_instances(s).instances, 1u);
  const FlattenResult r = flatten(s);
  ASSERT_EQ(r.instances.size(), 1u);
  EXPECT_EQ(r.instances[0].node, NodeId(s.nodes.size() - 1));
}

TEST(GraphCounts, CyclesAreCutAsFlattenCutsThem) {
  Scene s;
  s.meshes.push_back(make_cube(1));
  s.materials.push_back({});
  s.nodes.push_back({"a", Mat4::identity(), 0, kNone, {1}});
  s.nodes.push_back({"b", Mat4::identity(), 0, kNone, {0, 7}});  // back to a, and a missing node
  s.roots = {0};
  const GraphCounts c = count_instances(s);
  EXPECT_TRUE(c.cyclic);
  EXPECT_EQ(c.instances, 2u);
  EXPECT_EQ(flatten(s).instances.size(), 2u);
}

}  // namespace
}  // namespace candela::scene
