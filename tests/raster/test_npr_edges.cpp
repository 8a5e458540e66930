// Object-space feature edges and their lines: the silhouette set is exactly the set of edges
// between a triangle facing the eye and one facing away, as the window-space signed areas of
// the projected triangles say (computed here independently: pairs of triangles sharing two
// corner positions, facing from the projected winding); creases and boundaries of a cube and
// a plane; lines on their own faces are not hidden by them, lines behind a surface are.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "raster/npr/feature_edges.h"
#include "raster/pipeline.h"
#include "scene/camera.h"
#include "scene/shapes.h"

namespace candela::raster::npr {
namespace {

using Point = std::array<float, 3>;
using EdgeKey = std::pair<Point, Point>;

Point key(Vec3 p) {
  return {p.x + 0.0f, p.y + 0.0f, p.z + 0.0f};
}
EdgeKey edge_key(Vec3 a, Vec3 b) {
  const Point pa = key(a), pb = key(b);
  return pa < pb ? EdgeKey{pa, pb} : EdgeKey{pb, pa};
}

// The oracle: window-space winding of every triangle, then every pair of triangles sharing an
// edge (two corner positions) with opposite windings.
std::set<EdgeKey> silhouettes_by_projection(const scene::Mesh& mesh, const Mat4& clip_from_object,
                                            int width, int height) {
  const size_t nt = mesh.triangle_count();
  std::vector<int> facing(nt);
  for (size_t f = 0; f < nt; ++f) {
    double x[3], y[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = mesh.positions[mesh.indices[3 * f + size_t(k)]];
      const Vec4 c = clip_from_object * Vec4{p.x, p.y, p.z, 1};
      EXPECT_GT(c.w, 0);  // the view keeps the mesh in front of the eye
      x[k] = (double(c.x) / c.w + 1) * 0.5 * width;
      y[k] = (double(c.y) / c.w + 1) * 0.5 * height;
    }
    const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    facing[f] = area > 0 ? 1 : area < 0 ? -1 : 0;
  }
  std::set<EdgeKey> out;
  for (size_t f = 0; f < nt; ++f)
    for (size_t g = f + 1; g < nt; ++g) {
      if (facing[f] == 0 || facing[g] == 0 || facing[f] == facing[g]) continue;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const Vec3 a0 = mesh.positions[mesh.indices[3 * f + size_t(i)]];
          const Vec3 a1 = mesh.positions[mesh.indices[3 * f + size_t((i + 1) % 3)]];
          const Vec3 b0 = mesh.positions[mesh.indices[3 * g + size_t(j)]];
          const Vec3 b1 = mesh.positions[mesh.indices[3 * g + size_t((j + 1) % 3)]];
          if (edge_key(a0, a1) == edge_key(b0, b1)) out.insert(edge_key(a0, a1));
        }
    }
  return out;
}

std::set<EdgeKey> silhouettes_extracted(const scene::Mesh& mesh, const Mat4& view_from_object,
                                        bool orthographic) {
  const MeshEdges edges = build_mesh_edges(mesh, 60);
  const Vec4 eye_view = orthographic ? Vec4{0, 0, 1, 0} : Vec4{0, 0, 0, 1};
  const Vec4 eye = *inverse(view_from_object) * eye_view;
  const Mat4& m = view_from_object;
  const float det = m.m[0][0] * (m.m[1][1] * m.m[2][2] - m.m[1][2] * m.m[2][1]) -
                    m.m[0][1] * (m.m[1][0] * m.m[2][2] - m.m[1][2] * m.m[2][0]) +
                    m.m[0][2] * (m.m[1][0] * m.m[2][1] - m.m[1][1] * m.m[2][0]);
  std::set<EdgeKey> out;
  for (const FeatureEdge& e : feature_edges(edges, mesh, eye, det < 0 ? -1.0f : 1.0f))
    if (e.kinds & kSilhouette) out.insert(edge_key(mesh.positions[e.a], mesh.positions[e.b]));
  return out;
}

struct View {
  bool orthographic;
  Mat4 world_from_object;
};

class Silhouettes : public ::testing::TestWithParam<View> {};

TEST_P(Silhouettes, AreExactlyTheEdgesBetweenFrontAndBackFacingTriangles) {
  const View v = GetParam();
  scene::Camera camera;
  camera.eye = {0.7f, 1.9f, 4.6f};
  camera.target = {0, 0, 0};
  camera.projection =
      v.orthographic ? scene::Projection::Orthographic : scene::Projection::Perspective;
  camera.ortho_height = 4;
  const auto cam = scene::camera_matrices(camera, 4.0f / 3.0f);
  ASSERT_TRUE(cam);
  for (const scene::Mesh& mesh : {scene::make_torus(1, 0.35f, 24, 12),
                                  scene::make_uv_sphere(1.2f, 20, 10), scene::make_cube(1.5f)}) {
    const Mat4 view_from_object = cam->view_from_world * v.world_from_object;
    const std::set<EdgeKey> expected =
        silhouettes_by_projection(mesh, cam->clip_from_view * view_from_object, 640, 480);
    const std::set<EdgeKey> got = silhouettes_extracted(mesh, view_from_object, v.orthographic);
    EXPECT_FALSE(expected.empty());
    EXPECT_EQ(got, expected) << mesh.triangle_count() << " triangles";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Views, Silhouettes,
    ::testing::Values(View{false, rotate_euler_xyz({31, 17, 5})},
                      View{true, rotate_euler_xyz({-23, 41, 12})},
                      // A mirroring instance: its windings flip with its orientation.
                      View{false, rotate_euler_xyz({12, -28, 3}) * scale({-1, 1.3f, 0.8f})}));

TEST(FeatureEdges, ACubeHasTwelveCreasesAndNoBoundaryAPlaneFourBoundaries) {
  // The cube's per-face vertices are welded by position, so its edges are shared.
  const scene::Mesh cube = scene::make_cube(1);
  const MeshEdges ce = build_mesh_edges(cube, 60);
  EXPECT_EQ(ce.edges.size(), 18u);  // 12 edges and 6 face diagonals
  size_t creases = 0, boundaries = 0;
  for (const MeshEdges::Edge& e : ce.edges)
    creases += (e.fixed_kinds & kCrease) != 0, boundaries += (e.fixed_kinds & kBoundary) != 0;
  EXPECT_EQ(creases, 12u);
  EXPECT_EQ(boundaries, 0u);
  // Above 90 degrees nothing of a cube is a crease.
  creases = 0;
  for (const MeshEdges::Edge& e : build_mesh_edges(cube, 95).edges)
    creases += (e.fixed_kinds & kCrease) != 0;
  EXPECT_EQ(creases, 0u);

  const MeshEdges pe = build_mesh_edges(scene::make_plane(1, 1, 3), 60);
  boundaries = 0;
  for (const MeshEdges::Edge& e : pe.edges) boundaries += (e.fixed_kinds & kBoundary) != 0;
  EXPECT_EQ(boundaries, 12u);  // 3 segments on each of 4 sides

  // A uv sphere's seam and poles weld: no boundary, and its pole fans' zero-area faces drop.
  const MeshEdges se = build_mesh_edges(scene::make_uv_sphere(1, 16, 8), 60);
  for (const MeshEdges::Edge& e : se.edges) EXPECT_EQ(e.fixed_kinds & kBoundary, 0);
}

scene::Scene plane_scene(bool occluded) {
  scene::Scene sc;
  sc.materials = {scene::Material{}};
  sc.meshes = {scene::make_plane(2, 2, 1), scene::make_plane(40, 40, 1)};
  // Tilted toward the camera, so depth varies along its edges.
  sc.nodes.push_back({"square", rotate_euler_xyz({60, 20, 0}), 0, 0, {}});
  sc.roots = {0};
  if (occluded) {
    sc.nodes.push_back({"wall", translate({0, 0, 2}) * rotate_euler_xyz({90, 0, 0}), 1, 0, {}});
    sc.roots.push_back(1);
  }
  sc.camera.eye = {0, 0, 5};
  sc.image.background = {1, 1, 1};
  sc.lights.push_back(scene::DirectionalLight{});
  return sc;
}

RasterStats draw_lines(const scene::Scene& sc, CullMode cull, int width = 1) {
  RasterSettings rs;
  rs.cull = cull;
  rs.npr.lines = true;
  rs.npr.line_width = width;
  auto fb = make_framebuffer(160, 120);
  auto st = render(sc, rs, *fb);
  EXPECT_TRUE(st) << (st ? "" : st.error().message);
  return st ? *st : RasterStats{};
}

TEST(FeatureLines, AreNotHiddenByTheirOwnFacesButByWhatIsInFront) {
  for (int width : {1, 3}) {
    // Culling the square's front face leaves the depth buffer empty: every line pixel passes.
    const RasterStats bare = draw_lines(plane_scene(false), CullMode::Front, width);
    const RasterStats on_faces = draw_lines(plane_scene(false), CullMode::Back, width);
    EXPECT_EQ(bare.npr_boundaries, 4u);
    EXPECT_GT(bare.npr_line_pixels, 100u);
    EXPECT_EQ(on_faces.npr_line_pixels, bare.npr_line_pixels) << "width " << width;
  }
  // A wall between the eye and the square (its own outline is outside the view) hides them.
  const RasterStats hidden = draw_lines(plane_scene(true), CullMode::None);
  EXPECT_EQ(hidden.npr_line_pixels, 0u);
}

// Lines are cut by the additional clipping planes as the surfaces are: a plane keeping x >= 0
// leaves the square's outline only on that side (the square spans x in [-1, 1] before its tilt,
// and the camera looks down -z, so window x < width/2 is world x < 0 near the centre).
TEST(FeatureLines, AreCutByTheClipPlanesAsTheSurfacesAre) {
  scene::Scene sc = plane_scene(false);
  const RasterStats whole = draw_lines(sc, CullMode::None);
  sc.clip_planes.push_back(scene::ClipPlane{{1, 0, 0, 0}});
  RasterSettings rs;
  rs.npr.lines = true;
  auto fb = make_framebuffer(160, 120);
  auto st = render(sc, rs, *fb);
  ASSERT_TRUE(st) << st.error().message;
  EXPECT_GT(st->npr_line_pixels, 0u);
  EXPECT_LT(st->npr_line_pixels, whole.npr_line_pixels * 3 / 4);
  for (int y = 0; y < fb->height; ++y)
    for (int x = 0; x < fb->width / 2 - 1; ++x) {
      const size_t i = fb->index(x, y);
      EXPECT_EQ(fb->r[i], 1.0f) << x << "," << y;  // nothing drawn left of the cut
      if (fb->r[i] != 1.0f) return;
    }
}

TEST(FeatureLines, BadSettingsAreRefusedWithTheirRange) {
  const scene::Scene sc = plane_scene(false);
  auto fb = make_framebuffer(32, 32);
  const auto refused = [&](auto change, const char* part) {
    RasterSettings rs;
    rs.npr.lines = true;
    change(rs.npr);
    auto st = render(sc, rs, *fb);
    ASSERT_FALSE(st);
    EXPECT_NE(st.error().message.find(part), std::string::npos) << st.error().message;
  };
  refused([](NprSettings& n) { n.line_width = 0; }, "line width must be 1 to 16");
  refused([](NprSettings& n) { n.line_width = 17; }, "line width must be 1 to 16");
  refused([](NprSettings& n) { n.crease_angle_deg = 180; }, "crease angle");
  refused([](NprSettings& n) { n.crease_angle_deg = 0; }, "crease angle");
  refused([](NprSettings& n) { n.toon_bands = 1; }, "toon bands must be 2 to 16");
  refused([](NprSettings& n) { n.hatch_scale = 0.1f; }, "hatch scale");
  refused([](NprSettings& n) { n.depth_threshold = -1; }, "depth threshold");
  refused([](NprSettings& n) { n.line_color = {-1, 0, 0}; }, "line colour");
}

}  // namespace
}  // namespace candela::raster::npr
