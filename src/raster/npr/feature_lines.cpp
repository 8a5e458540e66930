// Feature lines (see feature_lines.h): per instance the eye in object space, the mesh's edges
// (built once per mesh), their kinds in this view, then each line with its depth offset.
#include "raster/npr/feature_lines.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "raster/geometry/user_planes.h"
#include "raster/line_3d.h"
#include "raster/npr/feature_edges.h"

namespace candela::raster::npr {
namespace {

float det3(const Mat4& m) {
  return m.m[0][0] * (m.m[1][1] * m.m[2][2] - m.m[1][2] * m.m[2][1]) -
         m.m[0][1] * (m.m[1][0] * m.m[2][2] - m.m[1][2] * m.m[2][0]) +
         m.m[0][2] * (m.m[1][0] * m.m[2][1] - m.m[1][1] * m.m[2][0]);
}

// |dz/dx| + |dz/dy| of a face's window depth per pixel; 0 when a corner is behind the eye
// (then only the constant offset applies).
float window_depth_slope(const Vec4* c, int width, int height) {
  double x[3], y[3], z[3];
  for (int k = 0; k < 3; ++k) {
    if (!(c[k].w > 0)) return 0;
    x[k] = (c[k].x / c[k].w + 1) * 0.5 * width;
    y[k] = (c[k].y / c[k].w + 1) * 0.5 * height;
    z[k] = (c[k].z / c[k].w + 1) * 0.5;
  }
  const double ax = x[1] - x[0], ay = y[1] - y[0], az = z[1] - z[0];
  const double bx = x[2] - x[0], by = y[2] - y[0], bz = z[2] - z[0];
  const double det = ax * by - ay * bx;
  if (!(std::abs(det) > 1e-12)) return kLineOffsetMax;  // edge-on: as steep as allowed
  const double dzdx = (az * by - bz * ay) / det, dzdy = (ax * bz - bx * az) / det;
  return static_cast<float>(std::abs(dzdx) + std::abs(dzdy));
}

}  // namespace

FeatureLineStats draw_feature_lines(const scene::Scene& scene, const scene::CameraMatrices& camera,
                                    bool orthographic, FrontFace front_face,
                                    const NprSettings& settings, LineClip line_clip,
                                    Framebuffer& fb, const Mat4* planes_eye_from_world) {
  FeatureLineStats stats;
  const Mat4& eye_from_world =
      planes_eye_from_world ? *planes_eye_from_world : camera.view_from_world;
  const Mat4 world_from_clip = inverse(camera.clip_from_world).value_or(Mat4{});
  const scene::FlattenResult flat = scene::flatten(scene);
  std::vector<std::optional<MeshEdges>> mesh_edges(scene.meshes.size());
  std::vector<Vec4> clip;
  // The eye in view space: the origin, or the direction +z toward an orthographic eye.
  const Vec4 eye_view = orthographic ? Vec4{0, 0, 1, 0} : Vec4{0, 0, 0, 1};
  const int w = settings.line_width;
  const int lo = -(w - 1) / 2, hi = w / 2;  // the stamp's extent around the line's pixel
  const float winding = front_face == FrontFace::Clockwise ? -1.0f : 1.0f;
  for (const scene::Instance& inst : flat.instances) {
    const scene::Mesh& mesh = scene.meshes[inst.mesh];
    const Mat4 view_from_object = camera.view_from_world * inst.world_from_object;
    const std::optional<Mat4> object_from_view = inverse(view_from_object);
    if (!object_from_view) continue;  // a singular transform draws no surface either
    if (!mesh_edges[inst.mesh])
      mesh_edges[inst.mesh] = build_mesh_edges(mesh, settings.crease_angle_deg);
    const MeshEdges& edges = *mesh_edges[inst.mesh];
    const Vec4 eye = *object_from_view * eye_view;
    const float facing_sign = det3(view_from_object) < 0 ? -winding : winding;
    const Mat4 clip_from_object = camera.clip_from_view * view_from_object;
    const UserClipPlanes user = clip_space_planes(
        scene::world_clip_planes(scene, inst.node, eye_from_world), world_from_clip);
    clip.resize(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      const Vec3 p = mesh.positions[i];
      clip[i] = clip_from_object * Vec4{p.x, p.y, p.z, 1};
    }
    const auto face_slope = [&](uint32_t f) {
      const Vec4 c[3] = {clip[mesh.indices[3 * size_t(f)]], clip[mesh.indices[3 * size_t(f) + 1]],
                         clip[mesh.indices[3 * size_t(f) + 2]]};
      return window_depth_slope(c, fb.width, fb.height);
    };
    for (const FeatureEdge& e : feature_edges(edges, mesh, eye, facing_sign)) {
      if (!is_finite(clip[e.a]) || !is_finite(clip[e.b])) continue;
      stats.silhouettes += (e.kinds & kSilhouette) != 0;
      stats.creases += (e.kinds & kCrease) != 0;
      stats.boundaries += (e.kinds & kBoundary) != 0;
      const float slope = std::max(face_slope(e.face0), face_slope(e.face1));
      const float offset =
          std::min(kLineOffsetMax, kLineOffsetUnits + (float(w) * 0.5f + 1) * slope);
      draw_clip_space_line(clip[e.a], clip[e.b], fb.width, fb.height, line_clip, user,
                           [&](int x, int y, double z) {
                             const float zl = static_cast<float>(z) - offset;
                             for (int dy = lo; dy <= hi; ++dy)
                               for (int dx = lo; dx <= hi; ++dx) {
                                 const int px = x + dx, py = y + dy;
                                 if (px < 0 || py < 0 || px >= fb.width || py >= fb.height)
                                   continue;
                                 const size_t i = fb.index(px, py);
                                 if (!(zl <= fb.depth[i])) continue;
                                 fb.r[i] = settings.line_color.x, fb.g[i] = settings.line_color.y;
                                 fb.b[i] = settings.line_color.z;
                                 ++stats.pixels;
                               }
                           });
    }
  }
  return stats;
}

}  // namespace candela::raster::npr
