// Wireframe drawing: unique edges per mesh (each shared edge once), transformed to clip space
// with the instance's matrix, then handed to the homogeneous line clipper and rasterizer.
#include "raster/wireframe.h"

#include <algorithm>
#include <unordered_set>

#include "raster/geometry/user_planes.h"
#include "raster/line_3d.h"

namespace candela::raster {

WireframeStats draw_wireframe(const scene::Scene& scene, const scene::CameraMatrices& camera,
                              Framebuffer& fb, bool depth_test, Color color, LineClip line_clip,
                              const Mat4* planes_eye_from_world) {
  WireframeStats stats;
  const Mat4& eye_from_world =
      planes_eye_from_world ? *planes_eye_from_world : camera.view_from_world;
  const Mat4 world_from_clip = inverse(camera.clip_from_world).value_or(Mat4{});
  const scene::FlattenResult flat = scene::flatten(scene);
  std::vector<Vec4> clip;
  std::unordered_set<uint64_t> seen;
  for (const scene::Instance& inst : flat.instances) {
    const scene::Mesh& mesh = scene.meshes[inst.mesh];
    const Mat4 clip_from_object = camera.clip_from_world * inst.world_from_object;
    const UserClipPlanes user = clip_space_planes(
        scene::world_clip_planes(scene, inst.node, eye_from_world), world_from_clip);
    clip.resize(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      const Vec3 p = mesh.positions[i];
      clip[i] = clip_from_object * Vec4{p.x, p.y, p.z, 1};
    }
    seen.clear();
    const auto edge = [&](uint32_t a, uint32_t b) {
      if (a >= clip.size() || b >= clip.size() || !is_finite(clip[a]) || !is_finite(clip[b]))
        return;
      const uint64_t key = uint64_t{std::min(a, b)} << 32 | std::max(a, b);
      if (!seen.insert(key).second) return;
      ++stats.edges;
      raster::draw_clip_space_line(
          clip[a], clip[b], fb.width, fb.height, line_clip, user, [&](int x, int y, double z) {
            const size_t i = fb.index(x, y);
            if (depth_test && !(static_cast<float>(z) <= fb.depth[i] + kEdgeDepthBias)) return;
            fb.r[i] = color.x, fb.g[i] = color.y, fb.b[i] = color.z;
            ++stats.pixels;
          });
    };
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      edge(mesh.indices[t], mesh.indices[t + 1]);
      edge(mesh.indices[t + 1], mesh.indices[t + 2]);
      edge(mesh.indices[t + 2], mesh.indices[t]);
    }
  }
  return stats;
}

}  // namespace candela::raster
