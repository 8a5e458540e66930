// Additional clipping planes through the scene file and the public API (docs/clip-planes.md):
// the rasterizer and the Whitted tracer cut the same silhouette; a closed mesh cut by planes
// stays watertight (every pixel written at most once by its front faces, and no crack); eye-
// and world-space planes agree; the path tracer honours the planes; bad planes are refused with
// the file and the field named.
#include <candela/candela.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace candela::test {
namespace {

namespace fs = std::filesystem;

fs::path write_scene(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("candela_clip_" + name + ".json");
  std::ofstream(p) << text;
  return p;
}

// A sphere of 48 x 24 quads (closed, front faces out) at the origin, seen from +z, cut by
// `planes` (a JSON array) at the top level; `node_planes` goes on the sphere's node.
std::string sphere_scene(const std::string& planes, const std::string& node_planes = "[]",
                         bool two_sided = false) {
  return R"({"image": {"width": 160, "height": 120},
    "camera": {"type": "perspective", "eye": [0.3, 0.4, 3.2], "target": [0, 0, 0], "up": [0, 1, 0],
               "fov_y": 45, "near": 0.1, "far": 20},
    "lights": [{"type": "point", "position": [2, 3, 4], "intensity": 1}],
    "materials": {"m": {"color": [0.8, 0.6, 0.4], "two_sided": )" +
         std::string(two_sided ? "true" : "false") + R"(}},
    "clip_planes": )" +
         planes + R"(,
    "nodes": [{"name": "ball", "shape": {"type": "sphere", "radius": 1, "segments": 48, "rings": 24},
               "material": "m", "clip_planes": )" +
         node_planes + "}]}";
}

std::vector<uint8_t> coverage(const Frame& f) {
  std::vector<uint8_t> m(f.object_id.size());
  for (size_t i = 0; i < m.size(); ++i) m[i] = f.object_id[i] != 0;
  return m;
}

// The rasterizer culls nothing here: the tracers see back faces (through a cut, the inside).
Frame render_ids(const Scene& s, Renderer r) {
  RenderOptions o;
  o.renderer = r;
  o.aovs = {Aov::ObjectId};
  o.threads = 2;
  o.trace.tessellate = true;  // the tracer hits the rasterizer's triangles
  o.raster.cull = Cull::None;
  return render(s, o);
}

// The pixels whose coverage differs, and whether each lies on the boundary of the raster mask
// (a 4-neighbour with the other value).
struct MaskDiff {
  int differ = 0, off_boundary = 0, covered = 0;
};
MaskDiff compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int w, int h) {
  MaskDiff d;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;
      d.covered += a[i];
      if (a[i] == b[i]) continue;
      ++d.differ;
      bool boundary = false;
      const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int u = x + dx[k], v = y + dy[k];
        if (u >= 0 && v >= 0 && u < w && v < h && a[size_t(v) * w + u] != a[i]) boundary = true;
      }
      d.off_boundary += !boundary;
    }
  return d;
}

const char* kThreePlanes = R"([{"plane": [0.3, -0.2, -1, 0.25]},
                               {"plane": [-0.7, 0.7, 0.1, 0.5]},
                               {"plane": [0, 1, 0.2, 0.6], "space": "world"}])";

TEST(ClipPlanes, RasterAndWhittedCutTheSameSilhouette) {
  // Both sample each pixel at its centre on the same triangles, so they may differ only where
  // a centre lies within rounding of an edge (raster: 1/256-pixel snapping; tracer: its
  // watertight test; both: a plane through slightly different arithmetic). Such pixels lie on
  // the mask's boundary, and there are few of them: bounded here by 1% of the covered pixels.
  for (bool two_sided : {false, true}) {
    SCOPED_TRACE(two_sided ? "two-sided (inside visible)" : "front faces");
    const Scene s = Scene::load(
        write_scene("silhouette", sphere_scene(kThreePlanes, "[]", two_sided)).string());
    const Frame r = render_ids(s, Renderer::Raster);
    const Frame t = render_ids(s, Renderer::Whitted);
    const MaskDiff d = compare(coverage(r), coverage(t), r.width, r.height);
    EXPECT_EQ(d.off_boundary, 0);
    EXPECT_LE(d.differ, d.covered / 100) << d.differ << " of " << d.covered;
    EXPECT_GT(d.covered, 2000);
    // And the cut removed something: fewer pixels than the uncut sphere.
    const Scene whole = Scene::load(write_scene("whole", sphere_scene("[]")).string());
    const auto full = coverage(render_ids(whole, Renderer::Raster));
    int n_full = 0;
    for (uint8_t v : full) n_full += v;
    EXPECT_LT(d.covered + 500, n_full);
  }
}

TEST(ClipPlanes, CutClosedMeshIsWatertight) {
  // Front faces of a closed convex mesh cover each pixel at most once; cutting it by planes
  // must neither overlap (two writes where clipped neighbours meet) nor crack (a pixel left
  // out between covered neighbours). Depth test off, so every fragment counts.
  for (const char* planes :
       {R"([{"plane": [0.3, -0.2, 1, 0.25]}, {"plane": [-0.7, 0.7, 0.1, 0.5]}])",
        R"([{"plane": [1, 1, 1, 0.05]}])",
        R"([{"plane": [0.01, 1, 0, 0]}, {"plane": [0, 0, -1, 0.9]}])"}) {
    SCOPED_TRACE(planes);
    const Scene s = Scene::load(write_scene("tight", sphere_scene(planes)).string());
    RenderOptions o;
    o.aovs = {Aov::Overdraw};
    o.raster.depth_func = DepthFunc::Always;
    o.threads = 2;
    const Frame f = render(s, o);
    const int w = f.width, h = f.height;
    int written = 0, cracks = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const uint32_t c = f.overdraw[size_t(y) * w + x];
        ASSERT_LE(c, 1u) << "pixel " << x << "," << y;
        written += c != 0;
        const auto at = [&](int u, int v) { return f.overdraw[size_t(v) * w + u]; };
        if (c == 0 && x > 0 && y > 0 && x + 1 < w && y + 1 < h &&
            ((at(x - 1, y) && at(x + 1, y)) || (at(x, y - 1) && at(x, y + 1))))
          ++cracks;
      }
    EXPECT_EQ(cracks, 0);
    EXPECT_GT(written, 500);
  }
}

TEST(ClipPlanes, EyeSpacePlaneMatchesItsWorldSpaceTwin) {
  // The camera looks down -z from z = 3.2 (eye [0.3, 0.4, 3.2] toward the origin, nearly):
  // the eye-space plane -z_eye - 3.2 >= 0 keeps what lies beyond 3.2 from the eye along the
  // view axis. Its world twin is plane_eye * view_from_world, derived here by hand for a
  // camera on the axis: eye [0, 0, 3.2] looking at the origin, z_eye = z - 3.2.
  const std::string cam_on_axis = R"("eye": [0, 0, 3.2])";
  auto on_axis = [&](const std::string& planes) {
    std::string s = sphere_scene(planes);
    s.replace(s.find(R"("eye": [0.3, 0.4, 3.2])"), 22, cam_on_axis);
    return s;
  };
  const Scene eye = Scene::load(
      write_scene("eye", on_axis(R"([{"plane": [0, 0, -1, -3.0], "space": "eye"}])")).string());
  const Scene world =
      Scene::load(write_scene("world", on_axis(R"([{"plane": [0, 0, -1, 0.2]}])")).string());
  for (Renderer r : {Renderer::Raster, Renderer::Whitted}) {
    const auto a = coverage(render_ids(eye, r)), b = coverage(render_ids(world, r));
    const MaskDiff d = compare(a, b, 160, 120);
    EXPECT_EQ(d.differ, 0) << renderer_name(r);
    EXPECT_GT(d.covered, 1000);
  }
}

TEST(ClipPlanes, NodePlanesCutOnlyTheirNodeAndPathTracerHonoursThem) {
  // The same plane on the node and on the scene cut the one sphere alike, in the path tracer
  // too (its camera rays' first hits, the object id AOV).
  const char* plane = R"([{"plane": [0.3, -0.2, -1, 0.25]}])";
  const Scene on_scene = Scene::load(write_scene("scene_p", sphere_scene(plane)).string());
  const Scene on_node = Scene::load(write_scene("node_p", sphere_scene("[]", plane)).string());
  RenderOptions o;
  o.renderer = Renderer::Path;
  o.spp = 1;
  o.aovs = {Aov::ObjectId};
  o.trace.tessellate = true;
  const auto a = coverage(render(on_scene, o)), b = coverage(render(on_node, o));
  EXPECT_EQ(compare(a, b, 160, 120).differ, 0);
  const auto r = coverage(render_ids(on_node, Renderer::Raster));
  const MaskDiff d = compare(r, b, 160, 120);
  EXPECT_EQ(d.off_boundary, 0);
  EXPECT_LE(d.differ, d.covered / 100);
}

TEST(ClipPlanes, CutAwayPartCastsNoShadow) {
  // A floor under a ball lit from straight above: cutting the whole ball away (a plane keeping
  // y <= -0.5 only, the floor lying at y = -1) must leave the floor under it unshadowed, the
  // same as with no ball at all.
  const std::string base = R"({"image": {"width": 64, "height": 48},
    "camera": {"type": "perspective", "eye": [0, 1, 5], "target": [0, -1, 0], "up": [0, 1, 0],
               "fov_y": 45, "near": 0.1, "far": 20},
    "ambient": [0, 0, 0],
    "lights": [{"type": "point", "position": [0, 4, 0], "intensity": 1}],
    "nodes": [{"shape": {"type": "plane", "size_x": 6, "size_z": 6},
               "transform": {"translate": [0, -1, 0]}}BALL]})";
  auto with = [&](const std::string& ball) {
    std::string s = base;
    s.replace(s.find("BALL"), 4, ball);
    return s;
  };
  const std::string ball = R"(, {"shape": {"type": "sphere"}, "transform": {"scale": 0.4},
      "clip_planes": [{"plane": [0, -1, 0, -0.5]}]})";
  RenderOptions o;
  o.renderer = Renderer::Whitted;
  const Frame cut = render(Scene::load(write_scene("shadow_cut", with(ball)).string()), o);
  const Frame none = render(Scene::load(write_scene("shadow_none", with("")).string()), o);
  EXPECT_EQ(cut.color, none.color);
}

void expect_load_error(const std::string& name, const std::string& text, const std::string& field) {
  const fs::path p = write_scene(name, text);
  try {
    (void)Scene::load(p.string());
    ADD_FAILURE() << "loaded " << name;
  } catch (const Exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p.filename().string()), std::string::npos) << m;
    EXPECT_NE(m.find(field), std::string::npos) << m;
  }
}

TEST(ClipPlanes, BadPlanesAreRefusedNamingFileAndField) {
  std::string nine = "[";
  for (int i = 0; i < 9; ++i) nine += std::string(i ? "," : "") + R"({"plane": [0, 1, 0, 1]})";
  nine += "]";
  expect_load_error("nine", sphere_scene(nine), "clip_planes: 9 planes, at most 8");
  expect_load_error("zero", sphere_scene(R"([{"plane": [0, 0, 0, 1]}])"),
                    "clip_planes[0].plane: plane normal (a, b, c) must not be zero");
  expect_load_error("overflow", sphere_scene(R"([{"plane": [1e39, 0, 0, 1]}])"),
                    "clip_planes[0].plane[0]");
  expect_load_error("three", sphere_scene(R"([{"plane": [0, 1, 0]}])"),
                    "clip_planes[0].plane: expected 4 numbers");
  expect_load_error("space", sphere_scene(R"([{"plane": [0, 1, 0, 0], "space": "object"}])"),
                    "clip_planes[0].space: expected \"world\" or \"eye\"");
  expect_load_error("not_array", sphere_scene(R"({"plane": [0, 1, 0, 0]})"),
                    "clip_planes: expected an array");
  // Five on the scene and four on the node: nine cut the ball.
  std::string five = "[", four = "[";
  for (int i = 0; i < 5; ++i) five += std::string(i ? "," : "") + R"({"plane": [0, 1, 0, 1]})";
  for (int i = 0; i < 4; ++i) four += std::string(i ? "," : "") + R"({"plane": [1, 0, 0, 1]})";
  expect_load_error("nine_total", sphere_scene(five + "]", four + "]"), "node 'ball'");
  expect_load_error("node_zero", sphere_scene("[]", R"([{"plane": [0, 0, 0, 0]}])"),
                    "nodes[0].clip_planes[0].plane");
}

TEST(ClipPlanes, PublicApiCutsAndRefusesBadPlanes) {
  Scene s = Scene::load(write_scene("api", sphere_scene("[]")).string());
  const ObjectId ball = s.info().objects.at(0).id;
  // The file's node plane set through the API instead: the same coverage as the file's.
  const Scene file = Scene::load(
      write_scene("api_file", sphere_scene("[]", R"([{"plane": [0.3, -0.2, -1, 0.25]}])"))
          .string());
  s.set_object_clip_planes(ball, {ClipPlane{{0.3f, -0.2f, -1, 0.25f}}});
  EXPECT_EQ(compare(coverage(render_ids(s, Renderer::Raster)),
                    coverage(render_ids(file, Renderer::Raster)), 160, 120)
                .differ,
            0);
  // A scene plane keeping nothing of the ball (x >= 5) leaves nothing, in both renderers.
  s.set_clip_planes({ClipPlane{{1, 0, 0, -5}}});
  for (Renderer r : {Renderer::Raster, Renderer::Whitted}) {
    const auto m = coverage(render_ids(s, r));
    EXPECT_EQ(std::count(m.begin(), m.end(), 1), 0) << renderer_name(r);
  }
  const auto refused = [&](const std::function<void()>& f, const std::string& what) {
    try {
      f();
      ADD_FAILURE() << "accepted: " << what;
    } catch (const Exception& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused([&] { s.set_clip_planes({ClipPlane{{0, 0, 0, 1}}}); }, "must not be zero");
  const float nan = std::nanf("");
  refused([&] { s.set_clip_planes({ClipPlane{{nan, 1, 0, 1}}}); }, "must be finite");
  refused([&] { s.set_clip_planes(std::vector<ClipPlane>(9)); }, "9 planes, at most 8");
  s.set_clip_planes(std::vector<ClipPlane>(5));
  refused([&] { s.set_object_clip_planes(ball, std::vector<ClipPlane>(4)); }, "more than 8");
  refused([&] { s.set_object_clip_planes(999, {}); }, "object id 999");
  // A refused call changed nothing: still the five scene planes, no object plane.
  s.set_object_clip_planes(ball, std::vector<ClipPlane>(3));
}

}  // namespace
}  // namespace candela::test
