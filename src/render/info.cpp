// Scene::info (candela/scene.h): what a scene holds, for `candela info` and for programs that
// inspect a loaded model before rendering it.
#include <candela/scene.h>

#include "render/convert.h"
#include "render/scene_impl.h"

namespace candela {

SceneInfo Scene::info() const {
  const scene::Scene& s = impl_->scene;
  SceneInfo info;
  info.meshes = s.meshes.size();
  for (const scene::Mesh& m : s.meshes)
    info.triangles += m.triangle_count(), info.vertices += m.vertex_count();
  for (size_t i = 0; i < s.nodes.size(); ++i) {
    const scene::Node& n = s.nodes[i];
    if (n.mesh == scene::kNone) continue;
    info.objects.push_back(
        {ObjectId(i + 1), n.name, n.mesh, (n.material == scene::kNone ? 0 : n.material) + 1});
  }
  for (const scene::Material& m : s.materials) {
    info.materials.push_back(m.name);
    if (m.emissive.x > 0 || m.emissive.y > 0 || m.emissive.z > 0) ++info.emissive_materials;
  }
  for (const scene::Texture& t : s.textures)
    info.textures.push_back({t.name, t.levels.empty() ? 0 : t.levels[0].width,
                             t.levels.empty() ? 0 : t.levels[0].height});
  for (const scene::Light& l : s.lights) {
    if (std::holds_alternative<scene::DirectionalLight>(l)) ++info.directional_lights;
    if (std::holds_alternative<scene::PointLight>(l)) ++info.point_lights;
    if (std::holds_alternative<scene::SpotLight>(l)) ++info.spot_lights;
  }
  info.environment = s.environment.has_value() || s.environment_map.has_value();
  info.width = s.image.width, info.height = s.image.height;
  info.camera = api::to_public(s.camera, float(s.image.width) / float(s.image.height));
  Bounds3 world;
  for (const scene::Instance& inst : scene::flatten(s).instances) {
    const Bounds3 b = scene::mesh_bounds(s.meshes[inst.mesh]);
    if (b.empty()) continue;
    for (int c = 0; c < 8; ++c)
      world.extend(transform_point(
          inst.world_from_object,
          {c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z}));
  }
  info.bounds_empty = world.empty();
  if (!world.empty())
    info.bounds_min = api::to_public(world.lo), info.bounds_max = api::to_public(world.hi);
  info.faces_dropped = impl_->faces_dropped;
  info.warnings = impl_->warnings;
  return info;
}

}  // namespace candela
