// Default framing: a Scene in, its camera (and a light when it has none) set so that the whole
// scene is in view. The bounding sphere of the world-space bounds (mesh bounds through each
// instance's transform, finite positions only) is fitted into the narrower field of view:
// distance = radius / sin(fov / 2).
#include "scene/frame_scene.h"

#include <algorithm>
#include <cmath>

namespace candela::scene {

void frame_scene_default(scene::Scene& scene, float aspect) {
  if (!(std::isfinite(aspect) && aspect > 0)) aspect = 1;
  Bounds3 world;
  const scene::FlattenResult flat = scene::flatten(scene);
  for (const scene::Instance& inst : flat.instances) {
    if (inst.mesh >= scene.meshes.size()) continue;
    const Bounds3 b = scene::mesh_bounds(scene.meshes[inst.mesh]);
    if (b.empty()) continue;
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner{k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z};
      const Vec3 p = transform_point(inst.world_from_object, corner);
      if (is_finite(p)) world.extend(p);
    }
  }
  if (world.empty() || !is_finite(world.lo) || !is_finite(world.hi))
    world = {{-1, -1, -1}, {1, 1, 1}};
  const Sphere s = bounding_sphere(world);
  const float radius = std::max(s.radius, 1e-3f);
  constexpr float kFovY = 45.0f;
  const float half_y = radians(kFovY) * 0.5f;
  const float half_x = std::atan(std::tan(half_y) * aspect);
  const float distance = radius / std::sin(std::min(half_x, half_y));
  const Vec3 dir = normalize(Vec3{0.25f, 0.35f, 1.0f});  // from the front, a little above
  scene::Camera cam;
  cam.eye = s.center + dir * distance;
  cam.target = s.center;
  cam.up = {0, 1, 0};
  cam.projection = scene::Projection::Perspective;
  cam.fov_y_deg = kFovY;
  cam.near = std::max(distance - radius, distance * 1e-3f) * 0.5f;
  cam.far = (distance + radius) * 2.0f;
  scene.camera = cam;
  if (scene.lights.empty())
    scene.lights.push_back(
        scene::DirectionalLight{normalize(Vec3{0.5f, -1.0f, -0.8f}), {1, 1, 1}, 1});
}

}  // namespace candela::scene
