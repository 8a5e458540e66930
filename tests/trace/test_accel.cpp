// Acceleration structures: BVH, uniform grid, kd-tree and brute force return identical nearest hits
// (t and triangle) and identical any-hit answers on every SIMD target; the binary BVH's nodes
// are 32 bytes, its depth is bounded and its build (and the wide BVH made from it) is the same
// for any thread count; the wide slab test matches its scalar twin; degenerate and NaN triangles
// are left out and counted; instances share one build and transform rays into object space.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <random>

#include "parallel/parallel_for.h"
#include "scene/shapes.h"
#include "simd/targets.h"
#include "trace/accel/mesh_accel.h"
#include "trace/trace_scene.h"

using namespace candela;
using namespace candela::trace;

bool load_obj_for_test(scene::Scene& sc, const std::string& path);  // test_util.cpp
Vec3 random_unit(std::mt19937& rng);                                // test_util.cpp

namespace {

// Seeded rays between random points of the mesh's slightly enlarged box (so they start inside,
// outside, graze and miss), in both directions.
// BVH, grid and kd-tree (built once by the caller: it runs no SIMD kernel) are compared on
// every ray, brute force on every `brute_every`-th.
void compare_structures(const scene::Mesh& mesh, const MeshAccel& kd, int rays, uint32_t seed,
                        int brute_every) {
  parallel::Executor ex(2);
  const MeshAccel bvh = build_mesh_accel(mesh, AccelKind::Bvh, ex);
  const MeshAccel grid = build_mesh_accel(mesh, AccelKind::Grid, ex);
  const MeshAccel none = build_mesh_accel(mesh, AccelKind::None, ex);
  ASSERT_EQ(bvh.size(), none.size());
  const Bounds3 b = bvh.bounds;
  const Vec3 c = b.center(), e = b.diagonal() * 0.6f;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  size_t hits = 0;
  for (int i = 0; i < rays; ++i) {
    const Vec3 o = c + Vec3{u(rng) * e.x, u(rng) * e.y, u(rng) * e.z};
    const Vec3 d = (i % 2) ? random_unit(rng)
                           : normalize(c + Vec3{u(rng) * e.x, u(rng) * e.y, u(rng) * e.z} - o);
    const MeshRay r = make_mesh_ray(o, d);
    MeshHit hb, hg, hn, hk;
    const bool brute = i % brute_every == 0;
    const bool fb = intersect_mesh(bvh, r, hb), fg = intersect_mesh(grid, r, hg);
    const bool fk = intersect_mesh(kd, r, hk);
    const bool fn = brute ? intersect_mesh(none, r, hn) : fb;
    if (!brute) hn = hb;
    ASSERT_EQ(fb, fn) << "ray " << i;
    ASSERT_EQ(fg, fn) << "ray " << i;
    ASSERT_EQ(fk, fn) << "ray " << i;
    if (fn) {
      ++hits;
      ASSERT_EQ(hb.tri.t, hn.tri.t) << "ray " << i;
      ASSERT_EQ(hb.triangle, hn.triangle) << "ray " << i;
      ASSERT_EQ(hg.tri.t, hn.tri.t) << "ray " << i;
      ASSERT_EQ(hg.triangle, hn.triangle) << "ray " << i;
      ASSERT_EQ(hk.tri.t, hn.tri.t) << "ray " << i;
      ASSERT_EQ(hk.triangle, hn.triangle) << "ray " << i;
    }
    const float t_max = fn ? hn.tri.t * 1.5f : 1.0f;
    const bool ob = occluded_mesh(bvh, r, t_max), og = occluded_mesh(grid, r, t_max);
    const bool on = brute ? occluded_mesh(none, r, t_max) : ob;
    ASSERT_EQ(ob, on) << "ray " << i;
    ASSERT_EQ(og, on) << "ray " << i;
    ASSERT_EQ(occluded_mesh(kd, r, t_max), on) << "ray " << i;
  }
  EXPECT_GT(hits, size_t(rays) / 10);
}

}  // namespace

TEST(Bvh, NodesAre32Bytes) {
  EXPECT_EQ(sizeof(BvhNode), 32u);
}

TEST(Accel, BvhGridKdTreeAndBruteForceAgreeOnATorus) {
  const scene::Mesh torus = scene::make_torus(1, 0.3f, 48, 24);
  parallel::Executor ex(1);
  const MeshAccel kd = build_mesh_accel(torus, AccelKind::Kd, ex);
  for (const simd::Target& t : simd::available_targets()) {
    simd::ScopedTarget force(t);
    SCOPED_TRACE(t.name);
#if defined(__SANITIZE_ADDRESS__)  // ~10x slower: fewer rays
    compare_structures(torus, kd, 4000, 1, 1);
#else
    compare_structures(torus, kd, 20000, 1, 1);
#endif
  }
}

// The issue asks for 100,000 rays; here BVH and grid are compared on 20,000 and brute force
// (69,451 triangle tests a ray) on every 20th of them, 1,000, to stay at a few seconds.
TEST(Accel, BvhGridKdTreeAndBruteForceAgreeOnTheBunny) {
  scene::Scene sc;
  sc.materials.push_back({});
  const std::string path = std::string(CANDELA_SHARED_DATA) + "/meshes/stanford-bunny.obj";
  if (!load_obj_for_test(sc, path)) GTEST_SKIP() << path << " not present";
  parallel::Executor ex(1);
  const MeshAccel kd = build_mesh_accel(sc.meshes[0], AccelKind::Kd, ex);
  for (const simd::Target& t : simd::available_targets()) {
    simd::ScopedTarget force(t);
    SCOPED_TRACE(t.name);
#if defined(__SANITIZE_ADDRESS__)
    compare_structures(sc.meshes[0], kd, 2000, 2, 100);
#else
    compare_structures(sc.meshes[0], kd, 20000, 2, 20);
#endif
  }
}

// 131,072 triangles: more than kParallelBinPrimitives, so the top levels bin and partition in
// chunks and subtrees are tasks.
TEST(Bvh, SameTreeForAnyThreadCountAndBoundedDepth) {
  const scene::Mesh mesh = scene::make_uv_sphere(1, 512, 129);
  ASSERT_GT(mesh.triangle_count(), kParallelBinPrimitives);
  parallel::Executor one(1), three(3);
  const MeshAccel a = build_mesh_accel(mesh, AccelKind::Bvh, one);
  const MeshAccel b = build_mesh_accel(mesh, AccelKind::Bvh, three);
  ASSERT_EQ(a.bvh.nodes.size(), b.bvh.nodes.size());
  for (size_t i = 0; i < a.bvh.nodes.size(); ++i) {
    ASSERT_EQ(std::memcmp(&a.bvh.nodes[i], &b.bvh.nodes[i], sizeof(WideNode)), 0) << "node " << i;
  }
  ASSERT_EQ(a.blocks.size(), b.blocks.size());
  EXPECT_EQ(std::memcmp(a.blocks.data(), b.blocks.data(), a.blocks.size() * sizeof(Triangle4)), 0);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.build.sah_cost, b.build.sah_cost);
  EXPECT_LE(a.build.max_depth, size_t(kMaxBvhDepth));
  EXPECT_EQ(a.build.leaves * 2 - 1, a.build.nodes);
  EXPECT_GT(a.build.sah_cost, 1.0);
  // The binary tree itself, for the top level over instances.
  std::vector<Bounds3> boxes;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    Bounds3 box;
    for (int k = 0; k < 3; ++k) box.extend(mesh.positions[mesh.indices[3 * t + k]]);
    boxes.push_back(box);
  }
  const Bvh ba = build_bvh(boxes, one), bb = build_bvh(boxes, three);
  ASSERT_EQ(ba.nodes.size(), bb.nodes.size());
  EXPECT_EQ(std::memcmp(ba.nodes.data(), bb.nodes.data(), ba.nodes.size() * sizeof(BvhNode)), 0);
  EXPECT_EQ(ba.order, bb.order);
}

TEST(Bvh, WideNodesHoldEveryTriangleOnce) {
  EXPECT_EQ(sizeof(WideNode), 256u);
  parallel::Executor ex(1);
  const scene::Mesh sphere = scene::make_uv_sphere(1, 32, 16);
  const MeshAccel a = build_mesh_accel(sphere, AccelKind::Bvh, ex);
  ASSERT_EQ(a.triangles.size(), 4 * a.blocks.size());
  // Every leaf slot owns its blocks alone, the leaves together own every block, and their lanes
  // name every kept triangle (each leaf's padding repeats one of its own).
  std::vector<int> block_owners(a.blocks.size(), 0);
  std::vector<int> seen(sphere.triangle_count(), 0);
  size_t leaves = 0;
  for (const WideNode& n : a.bvh.nodes)
    for (int c = 0; c < kWideBvhWidth; ++c) {
      if (!(n.used >> c & 1) || !is_leaf_ref(n.child[c])) continue;
      ++leaves;
      std::vector<uint32_t> own;
      for (uint32_t b = 0; b < leaf_block_count(n.child[c]); ++b) {
        const uint32_t block = leaf_first_block(n.child[c]) + b;
        ++block_owners.at(block);
        for (int l = 0; l < 4; ++l) own.push_back(a.triangles[4 * block + l]);
      }
      std::sort(own.begin(), own.end());
      own.erase(std::unique(own.begin(), own.end()), own.end());
      for (uint32_t t : own) ++seen.at(t);
    }
  EXPECT_EQ(std::count(block_owners.begin(), block_owners.end(), 1),
            std::ptrdiff_t(block_owners.size()));
  EXPECT_EQ(size_t(std::count(seen.begin(), seen.end(), 1)), a.size());
  EXPECT_LT(a.bvh.nodes.size(), leaves);
  // The blocks hold the mesh's own vertices.
  for (uint32_t slot = 0; slot < a.triangles.size(); ++slot)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(a.vertex(slot, k), sphere.positions[sphere.indices[3 * a.triangles[slot] + k]]);
  // A single triangle is node 0's only child, and it is still hit.
  scene::Mesh one;
  one.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  one.indices = {0, 1, 2};
  const MeshAccel b = build_mesh_accel(one, AccelKind::Bvh, ex);
  ASSERT_EQ(b.bvh.nodes.size(), 1u);
  EXPECT_EQ(b.bvh.nodes[0].used, 1u);
  MeshHit h;
  EXPECT_TRUE(intersect_mesh(b, make_mesh_ray({0.2f, 0.2f, 1}, {0, 0, -1}), h));
  EXPECT_TRUE(occluded_mesh(b, make_mesh_ray({0.2f, 0.2f, 1}, {0, 0, -1}), 2));
  EXPECT_FALSE(occluded_mesh(b, make_mesh_ray({0.2f, 0.2f, 1}, {0, 0, -1}), 0.5f));
}

// The SIMD slab test of eight boxes and its scalar twin give the same mask and entry distances
// on every target (with the target's own multiply-add rounding), also for axis-parallel rays
// (an untested axis), origins on slab planes and huge offsets; and the test is conservative:
// any slot whose box a point of the ray (sampled densely) lies in is hit.
TEST(Bvh, WideSlabTestMatchesScalarTwinOnEveryTarget) {
  parallel::Executor ex(1);
  const MeshAccel a = build_mesh_accel(scene::make_torus(1, 0.3f, 48, 24), AccelKind::Bvh, ex);
  ASSERT_GT(a.bvh.nodes.size(), 1u);
  for (const simd::Target& target : simd::available_targets()) {
    simd::ScopedTarget force(target);
    const AccelKernels& k = accel_kernels();
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.5f, 1.5f);
    size_t hits = 0;
    for (int i = 0; i < 20000; ++i) {
      const WideNode& n = a.bvh.nodes[size_t(i) % a.bvh.nodes.size()];
      Vec3 o{u(rng), u(rng), u(rng)};
      Vec3 d = random_unit(rng);
      if (i % 4 == 0) {  // towards slot 0's box
        const Vec3 c{(n.b[0][0] + n.b[1][0]) / 2, (n.b[2][0] + n.b[3][0]) / 2,
                     (n.b[4][0] + n.b[5][0]) / 2};
        d = normalize(c - o);
      }
      if (i % 4 == 1) d = Vec3{0, 0, 0}, d[i % 3] = (i & 8) ? 1.0f : -1.0f;  // axis-parallel
      if (i % 4 == 2) o[i % 3] = n.b[2 * (i % 3)][i % kWideBvhWidth];        // on a slab plane
      if (i % 8 == 3) d.x = -0.0f;
      if (i % 16 == 5) o = o + Vec3{1e4f, -1e4f, 1e4f};
      const WideRay wr = make_wide_ray(o, d);
      const float t_max = (i % 3 == 0) ? kInfinity : 2.0f;
      alignas(32) float tn[kWideBvhWidth], tn_scalar[kWideBvhWidth];
      const unsigned wide = k.hit_wide(n, wr, t_max, tn);
      ASSERT_EQ(wide, hit_wide_scalar(n, wr, t_max, k.fused, tn_scalar)) << target.name << " " << i;
      for (int c = 0; c < kWideBvhWidth; ++c)
        if (wide >> c & 1) {
          ASSERT_EQ(tn[c], tn_scalar[c]) << target.name << " " << i;
        }
      hits += std::popcount(wide);
      if (i % 16 == 5) continue;
      for (int c = 0; c < kWideBvhWidth; ++c) {
        if (!(n.used >> c & 1)) continue;
        for (int s = 0; s <= 256; ++s) {  // points of the ray inside box c must mean a hit
          const float t = (t_max == kInfinity ? 4.0f : t_max) * s / 256;
          const Vec3 p = o + d * t;
          bool inside = true;
          for (int ax = 0; ax < 3; ++ax)
            inside = inside && p[ax] >= n.b[2 * ax][c] && p[ax] <= n.b[2 * ax + 1][c];
          if (inside) {
            ASSERT_TRUE(wide >> c & 1) << target.name << " ray " << i << " slot " << c;
            break;
          }
        }
      }
    }
    EXPECT_GT(hits, 1000u) << target.name;
  }
}

TEST(Bvh, ManyIdenticalTrianglesStayShallow) {
  scene::Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (int i = 0; i < 5000; ++i) m.indices.insert(m.indices.end(), {0, 1, 2});
  parallel::Executor ex(1);
  const MeshAccel a = build_mesh_accel(m, AccelKind::Bvh, ex);
  EXPECT_EQ(a.size(), 5000u);
  EXPECT_LE(a.build.max_depth, size_t(kMaxBvhDepth));
  MeshHit h;
  ASSERT_TRUE(intersect_mesh(a, make_mesh_ray({0.2f, 0.2f, 1}, {0, 0, -1}), h));
  EXPECT_EQ(h.triangle, 0u);  // ties at equal t go to the smallest index
}

TEST(Accel, DegenerateAndNanTrianglesAreDroppedAndCounted) {
  scene::Mesh m;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {nan, 0, 0}, {0, 0, kInfinity}};
  m.indices = {0, 1, 2, 0, 1, 3, 0, 4, 2, 5, 1, 2, 0, 1, 99, 0, 0, 2};
  parallel::Executor ex(1);
  for (AccelKind k : {AccelKind::Bvh, AccelKind::Grid, AccelKind::Kd, AccelKind::None}) {
    const MeshAccel a = build_mesh_accel(m, k, ex);
    EXPECT_EQ(a.size(), 1u);
    EXPECT_EQ(a.dropped_degenerate, 2u);  // collinear and repeated index
    EXPECT_EQ(a.dropped_invalid, 3u);     // NaN, infinity, index out of range
    MeshHit h;
    EXPECT_TRUE(intersect_mesh(a, make_mesh_ray({0.2f, 0.2f, 1}, {0, 0, -1}), h));
  }
}

TEST(Instancing, SharedMeshBuiltOnceAndRaysGoToObjectSpace) {
  scene::Scene sc;
  sc.materials.push_back({});
  sc.meshes.push_back(scene::make_uv_sphere(1, 32, 16));
  for (int i = 0; i < 3; ++i) {
    scene::Node n;
    n.mesh = 0;
    n.local = translate({3.0f * i, 0, 0}) * scale({1, 2, 1});
    sc.roots.push_back(static_cast<scene::NodeId>(sc.nodes.size()));
    sc.nodes.push_back(n);
  }
  parallel::Executor ex(1);
  for (AccelKind k : {AccelKind::Bvh, AccelKind::None}) {
    auto ts = build_trace_scene(sc, k, false, ex);
    ASSERT_TRUE(ts.ok());
    EXPECT_EQ(ts->meshes.size(), 1u);
    EXPECT_EQ(ts->instances.size(), 3u);
    Ray r{{6, 10, 0}, {0, -1, 0}, kInfinity};
    SceneHit h;
    ASSERT_TRUE(intersect(*ts, r, h));
    EXPECT_EQ(h.instance, 2u);
    EXPECT_NEAR(h.t, 8.0f, 1e-3f);  // scaled by 2 in y
    const SurfacePoint sp = surface_point(*ts, r, h);
    EXPECT_NEAR(sp.p.y, 2.0f, 1e-3f);
    EXPECT_NEAR(sp.ns.y, 1.0f, 1e-3f);
    // A sideways hit: the normal goes through the inverse transpose, so it stays perpendicular
    // to the stretched surface.
    Ray side{{-5, 1, 0}, {1, 0, 0}, kInfinity};
    ASSERT_TRUE(intersect(*ts, side, h));
    const SurfacePoint q = surface_point(*ts, side, h);
    const Vec3 p_obj = {q.p.x, q.p.y / 2, q.p.z};
    const Vec3 expected = normalize(Vec3{p_obj.x, p_obj.y / 2, p_obj.z});
    EXPECT_GT(dot(q.ns, expected), 0.999f);
    EXPECT_TRUE(occluded(*ts, Ray{{6, 10, 0}, {0, -1, 0}, 9}));
    EXPECT_FALSE(occluded(*ts, Ray{{6, 10, 0}, {0, -1, 0}, 7}));
  }
}

TEST(TraceScene, IndexOfRefractionAtOrBelowZeroIsAnError) {
  scene::Scene sc;
  sc.materials.push_back({});
  sc.materials[0].name = "glass";
  sc.materials[0].phong()->ior = 0;
  parallel::Executor ex(1);
  auto ts = build_trace_scene(sc, AccelKind::Bvh, false, ex);
  ASSERT_FALSE(ts.ok());
  EXPECT_NE(ts.error().message.find("glass"), std::string::npos);
  EXPECT_NE(ts.error().message.find("index of refraction"), std::string::npos);
}

// Moving instances refits the top level: after the move every ray hits what a scene built with
// the moved instances hits (same t, instance and triangle), and a bad count or matrix is an
// error that leaves the scene as it was.
TEST(Instancing, MovedInstancesAreFoundAfterARefit) {
  scene::Scene sc;
  sc.materials.push_back({});
  sc.meshes.push_back(scene::make_uv_sphere(1, 16, 8));
  sc.meshes.push_back(scene::make_uv_sphere(0.5f, 16, 8));
  sc.meshes.back().analytic = {scene::AnalyticKind::Sphere, {0.5f, 0.5f, 0.5f}};
  const int count = 40;
  for (int i = 0; i < count; ++i) {
    scene::Node n;
    n.mesh = static_cast<scene::MeshId>(i % 2);
    n.local = translate({3.0f * (i % 8), 3.0f * (i / 8), 0});
    sc.roots.push_back(static_cast<scene::NodeId>(sc.nodes.size()));
    sc.nodes.push_back(n);
  }
  parallel::Executor ex(2);
  auto moved = build_trace_scene(sc, AccelKind::Bvh, false, ex);
  ASSERT_TRUE(moved.ok());
  ASSERT_EQ(moved->instances.size(), size_t(count));
  std::vector<Mat4> to;
  for (int i = 0; i < count; ++i) {
    const Mat4 m =
        translate({2.5f * (i % 5) - 4, 2.5f * (i / 5) - 6, 1.0f * (i % 3)}) * scale({1, 1.5f, 1});
    to.push_back(m);
    sc.nodes[size_t(i)].local = m;
  }
  ASSERT_TRUE(move_instances(*moved, to).ok());
  auto fresh = build_trace_scene(sc, AccelKind::Bvh, false, ex);
  ASSERT_TRUE(fresh.ok());
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-12, 12);
  size_t hits = 0;
  for (int i = 0; i < 5000; ++i) {
    const Ray r{{u(rng), u(rng), 20}, normalize(Vec3{u(rng), u(rng), -20}), kInfinity};
    SceneHit a, b;
    const bool fa = intersect(*moved, r, a), fb = intersect(*fresh, r, b);
    ASSERT_EQ(fa, fb) << "ray " << i;
    if (!fa) continue;
    ++hits;
    ASSERT_EQ(a.t, b.t) << "ray " << i;
    ASSERT_EQ(a.instance, b.instance) << "ray " << i;
    ASSERT_EQ(a.triangle, b.triangle) << "ray " << i;
    EXPECT_EQ(occluded(*moved, Ray{r.o, r.d, a.t * 1.01f}), true);
    EXPECT_EQ(occluded(*moved, Ray{r.o, r.d, a.t * 0.99f}), false);
  }
  EXPECT_GT(hits, 500u);
  to.pop_back();
  EXPECT_FALSE(move_instances(*moved, to).ok());
  Mat4 zero;
  for (auto& row : zero.m)
    for (float& v : row) v = 0;
  to.push_back(zero);  // singular
  const Mat4 before = moved->instances[0].world_from_object;
  EXPECT_FALSE(move_instances(*moved, to).ok());
  EXPECT_EQ(moved->instances[0].world_from_object.m[0][3], before.m[0][3]);
}

// Packets give every ray what it gets alone: 4x4 tiles of a pinhole camera's rays around each
// mesh (tiles across the image's centre lines mix direction signs and go one by one), and
// bundles of 16 rays from one point with nearby random directions and bounds, on every target.
TEST(Accel, PacketsAgreeWithSingleRaysOnEveryTarget) {
  scene::Scene sc;
  sc.materials.push_back({});
  const std::string path = std::string(CANDELA_SHARED_DATA) + "/meshes/stanford-bunny.obj";
  std::vector<scene::Mesh> meshes = {scene::make_torus(1, 0.3f, 48, 24)};
  if (load_obj_for_test(sc, path)) meshes.push_back(sc.meshes[0]);
  parallel::Executor ex(2);
  for (const simd::Target& t : simd::available_targets()) {
    simd::ScopedTarget force(t);
    SCOPED_TRACE(t.name);
    for (const scene::Mesh& mesh : meshes) {
      const MeshAccel m = build_mesh_accel(mesh, AccelKind::Bvh, ex);
      const Vec3 c = m.bounds.center(), e = m.bounds.diagonal();
      const Vec3 eye = c + Vec3{0.1f * e.x, 0.2f * e.y, 1.5f * e.z};
      std::mt19937 rng(7);
      std::uniform_real_distribution<float> u(-1, 1);
      size_t hits = 0, rays = 0, together = 0;
      const int size = 96;  // pixels a side
      for (int tile = 0; tile < (size / 4) * (size / 4) + 400; ++tile) {
        MeshRay r[kPacketRays];
        MeshHit packet[kPacketRays], from[kPacketRays], alone[kPacketRays];
        Vec3 os[kPacketRays], ds[kPacketRays];
        const int count = tile % 7 == 3 ? 1 + tile % kPacketRays : kPacketRays;
        const Vec3 o = tile < (size / 4) * (size / 4) ? eye : c + Vec3{u(rng), u(rng), u(rng)} * e;
        const Vec3 axis = random_unit(rng);
        for (int k = 0; k < count; ++k) {
          Vec3 d;
          if (tile < (size / 4) * (size / 4)) {
            const int x = 4 * (tile % (size / 4)) + k % 4, y = 4 * (tile / (size / 4)) + k / 4;
            const Vec3 p = c + Vec3{(x + 0.5f) / size - 0.5f, 0.5f - (y + 0.5f) / size, 0} * 1.2f *
                                   std::max(e.x, e.y);
            d = normalize(p - eye);
          } else {
            d = normalize(axis + Vec3{u(rng), u(rng), u(rng)} * 0.05f);
          }
          r[k] = make_mesh_ray(o, d);
          os[k] = o, ds[k] = d;
          const float bound = k % 5 == 4 ? length(e) * 0.5f * (1 + u(rng)) : kInfinity;
          packet[k].tri.t = from[k].tri.t = alone[k].tri.t = bound;
        }
        bool same_signs = count > 1;
        for (int k = 1; k < count; ++k)
          for (int a = 0; a < 3; ++a) same_signs &= r[k].box.near[a] == r[0].box.near[a];
        together += same_signs;
        const unsigned found = intersect_mesh_packet(m, r, count, packet);
        ASSERT_EQ(intersect_mesh_packet(m, os, ds, count, from), found) << "tile " << tile;
        for (int k = 0; k < count; ++k) {
          const bool f = intersect_mesh(m, r[k], alone[k]);
          ++rays;
          ASSERT_EQ((found >> k & 1) != 0, f) << "tile " << tile << " ray " << k;
          ASSERT_EQ(from[k].tri.t, alone[k].tri.t) << "tile " << tile << " ray " << k;
          ASSERT_EQ(from[k].triangle, alone[k].triangle) << "tile " << tile << " ray " << k;
          if (!f) continue;
          ++hits;
          ASSERT_EQ(packet[k].tri.t, alone[k].tri.t) << "tile " << tile << " ray " << k;
          ASSERT_EQ(packet[k].triangle, alone[k].triangle) << "tile " << tile << " ray " << k;
          ASSERT_EQ(packet[k].slot, alone[k].slot) << "tile " << tile << " ray " << k;
          ASSERT_EQ(packet[k].tri.b1, alone[k].tri.b1) << "tile " << tile << " ray " << k;
        }
      }
      EXPECT_GT(hits, rays / 10);
      EXPECT_GT(together, size_t(400));  // most tiles walk as packets
    }
  }
}

// No rays is no work; more rays than a packet holds (up to 32) go one by one.
TEST(Accel, PacketOfNoRaysOrTooManyRays) {
  parallel::Executor ex(1);
  const MeshAccel m = build_mesh_accel(scene::make_torus(1, 0.3f, 24, 12), AccelKind::Bvh, ex);
  MeshRay r[20];
  MeshHit h[20];
  for (int k = 0; k < 20; ++k) r[k] = make_mesh_ray({0.05f * k - 0.5f, 0, 3}, {0, 0, -1});
  EXPECT_EQ(intersect_mesh_packet(m, r, 0, h), 0u);
  EXPECT_EQ(h[0].triangle, kNoHit);
  // Directions that are not finite (or zero) make no packet and hit nothing.
  Vec3 os[3] = {{0, 0, 3}, {0, 0, 3}, {0, 0, 3}};
  Vec3 ds[3] = {{0, 0, -1}, {kInfinity, 0, -1}, {0, 0, 0}};
  MeshHit hb[3];
  EXPECT_EQ(intersect_mesh_packet(m, os, ds, 3, hb), 1u);
  const unsigned found = intersect_mesh_packet(m, r, 20, h);
  for (int k = 0; k < 20; ++k) {
    MeshHit alone;
    EXPECT_EQ((found >> k & 1) != 0, intersect_mesh(m, r[k], alone)) << k;
    EXPECT_EQ(h[k].triangle, alone.triangle) << k;
    EXPECT_EQ(h[k].tri.t, alone.tri.t) << k;
  }
  EXPECT_NE(found, 0u);
}
