// End-of-load checks (see scene_checks.h).
#include "io/scene_checks.h"

#include <cstdio>

#include "scene/camera.h"
#include "scene/frame_scene.h"

namespace candela::io {
namespace {

std::string vec_text(Vec3 v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g)", double(v.x), double(v.y), double(v.z));
  return buf;
}

// The finite world bounds of what the scene draws (as frame_scene_default sees them).
Bounds3 world_bounds(const scene::Scene& scene) {
  Bounds3 world;
  for (const scene::Instance& inst : scene::flatten(scene).instances) {
    const Bounds3 b = scene::mesh_bounds(scene.meshes[inst.mesh]);
    if (b.empty()) continue;
    for (int k = 0; k < 8; ++k) {
      const Vec3 p = transform_point(
          inst.world_from_object,
          {k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z});
      if (is_finite(p)) world.extend(p);
    }
  }
  return world;
}

}  // namespace

Status check_scene_size(const scene::Scene& scene, const std::string& path, const Limits& limits,
                        LoadStats& stats) {
  const scene::GraphCounts c = scene::count_instances(scene);
  stats.instances = c.instances;
  stats.instanced_triangles = c.triangles;
  const auto too_many = [&](uint64_t n, const char* what, uint64_t limit, const char* option) {
    return Error{path, 0,
                 "the scene graph expands to " +
                     (n == UINT64_MAX ? std::string("more than 2^64") : std::to_string(n)) + " " +
                     what + " (" + std::to_string(scene.nodes.size()) + " nodes, " +
                     std::to_string(scene.meshes.size()) + " meshes), over the limit of " +
                     std::to_string(limit) + " (" + option + " raises it)",
                 true};
  };
  if (c.instances > limits.max_instances)
    return too_many(c.instances, "instances", limits.max_instances, "--max-instances");
  if (c.triangles > limits.max_triangles)
    return too_many(c.triangles, "triangles to draw", limits.max_triangles, "--max-triangles");
  return {};
}

Status report_model_drops(const std::string& path, const LoadStats& before, LoadStats& stats,
                          bool strict) {
  const size_t bad = stats.faces_bad_index - before.faces_bad_index;
  const size_t few = stats.faces_too_few_corners - before.faces_too_few_corners;
  const size_t many = stats.faces_too_many_corners - before.faces_too_many_corners;
  const size_t crossing = stats.faces_self_intersecting - before.faces_self_intersecting;
  const size_t points = stats.points_lines_dropped - before.points_lines_dropped;
  const size_t triangles = stats.triangles_loaded - before.triangles_loaded;
  std::string why;
  const auto add = [&](size_t n, const char* what) {
    if (n) why += (why.empty() ? "" : ", ") + std::to_string(n) + " " + what;
  };
  add(bad, "faces with bad indices");
  add(few, "faces with fewer than 3 corners");
  add(many, "faces with more than 255 corners");
  add(crossing, "polygons crossing themselves");
  add(points, "point or line elements (not drawn)");
  if (triangles == 0) {
    const std::string msg =
        "nothing to draw: no triangles" + (why.empty() ? std::string() : " (dropped: " + why + ")");
    if (strict) return Error{path, 0, msg + " (--strict)"};
    stats.warnings.push_back(path + ": " + msg);
    return {};
  }
  if (strict && bad + few + many + crossing > 0)
    return Error{path, 0, "dropped " + why + " (--strict)"};
  return {};
}

Status check_camera(const scene::Scene& scene, const std::string& path) {
  const float aspect = float(scene.image.width) / float(scene.image.height);
  if (auto m = scene::camera_matrices(scene.camera, aspect); !m) {
    Error e = m.error();
    e.file = path;
    return e;
  }
  return {};
}

Status frame_automatically(scene::Scene& scene, const std::string& path) {
  scene::frame_scene_default(scene, float(scene.image.width) / float(scene.image.height));
  const float aspect = float(scene.image.width) / float(scene.image.height);
  if (auto m = scene::camera_matrices(scene.camera, aspect); !m) {
    const Bounds3 b = world_bounds(scene);
    return Error{path, 0,
                 "the automatic camera cannot frame the model: its bounds " + vec_text(b.lo) +
                     " to " + vec_text(b.hi) + " are too large for float arithmetic (" +
                     m.error().message + "); give the scene a camera or scale the model"};
  }
  return {};
}

}  // namespace candela::io
