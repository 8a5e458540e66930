// candela::Scene (candela/scene.h): loading through io/, building through convert.h, and the
// copy-on-write sharing of the internal scene between copies.
#include <candela/error.h>
#include <candela/scene.h>

#include <cmath>

#include "core/fixed.h"
#include "core/timer.h"
#include "io/scene_file.h"
#include "io/views_file.h"
#include "render/convert.h"
#include "render/errors.h"
#include "render/limits_convert.h"
#include "render/scene_impl.h"
#include "scene/camera.h"
#include "scene/clip_planes.h"
#include "scene/demo.h"

namespace candela {

using api::raise;

Scene::Scene() : impl_(std::make_shared<Impl>()) {
  impl_->scene.materials.push_back(scene::Material{});
}
Scene::~Scene() = default;
Scene::Scene(const Scene&) = default;
Scene& Scene::operator=(const Scene&) = default;
Scene::Scene(Scene&& o) noexcept : impl_(std::move(o.impl_)) {
  o.impl_ = nullptr;
}
Scene& Scene::operator=(Scene&& o) noexcept {
  impl_.swap(o.impl_);
  return *this;
}

Scene::Impl& Scene::mutable_impl() {
  if (!impl_) impl_ = std::make_shared<Impl>();  // a moved-from scene is empty again
  if (impl_.use_count() > 1) impl_ = std::make_shared<Impl>(*impl_);
  if (impl_->scene.materials.empty()) impl_->scene.materials.push_back(scene::Material{});
  return *impl_;
}

Scene Scene::load(const std::string& path, const LoadOptions& options) {
  io::LoadOptions lo;
  lo.camera = options.camera;
  lo.allow_outside_paths = options.allow_outside_paths;
  lo.strict = options.strict;
  lo.limits = api::to_internal(options.limits);
  if (options.progress)
    lo.progress = [&options](const std::string& file, const char* stage, uint64_t done,
                             uint64_t total) { return options.progress(file, stage, done, total); };
  io::LoadStats stats;
  Stopwatch load_time;
  auto loaded = io::load_scene_file(path, lo, &stats);
  if (!loaded) raise(loaded.error());
  Scene s;
  s.impl_->scene = std::move(loaded).value();
  s.impl_->warnings = std::move(stats.warnings);
  s.impl_->faces_dropped = stats.faces_dropped;
  LoadReport& r = s.impl_->load;
  r.faces_bad_index = stats.faces_bad_index;
  r.faces_too_few_corners = stats.faces_too_few_corners;
  r.faces_too_many_corners = stats.faces_too_many_corners;
  r.points_lines_dropped = stats.points_lines_dropped;
  r.instances = stats.instances;
  r.instanced_triangles = stats.instanced_triangles;
  r.memory_bytes = stats.memory_bytes;
  r.ms = load_time.milliseconds();
  if (s.impl_->scene.materials.empty()) s.impl_->scene.materials.push_back(scene::Material{});
  return s;
}

std::vector<size_t> Scene::draw_triangles() const {
  const scene::Scene& s = impl_->scene;
  std::vector<size_t> out;
  for (const scene::Instance& inst : scene::flatten(s).instances)
    out.push_back(s.meshes[inst.mesh].triangle_count());
  return out;
}

Scene Scene::draws(size_t first, size_t end) const {
  const scene::Scene& s = impl_->scene;
  const std::vector<scene::Instance> all = scene::flatten(s).instances;
  if (first > end || end > all.size())
    raise("draws " + std::to_string(first) + " to " + std::to_string(end) + ": the scene has " +
          std::to_string(all.size()) + " draws");
  Scene out;
  scene::Scene& d = out.impl_->scene;
  d.image = s.image, d.camera = s.camera, d.ambient_light = s.ambient_light;
  d.lights = s.lights, d.materials = s.materials, d.textures = s.textures;
  d.environment = s.environment, d.environment_map = s.environment_map;
  d.clip_planes = s.clip_planes;
  d.meshes.resize(s.meshes.size());
  // Each kept draw becomes a root node placed by its world transform: flattening it gives the
  // same instance (the root's world matrix is its local one, unmultiplied).
  for (size_t i = first; i < end; ++i) {
    const scene::Instance& inst = all[i];
    if (d.meshes[inst.mesh].triangle_count() == 0) d.meshes[inst.mesh] = s.meshes[inst.mesh];
    scene::Node n;
    n.name = s.nodes[inst.node].name;
    n.local = inst.world_from_object;
    n.mesh = inst.mesh;
    n.material = inst.material;
    for (const scene::NodeClipPlane& c : s.node_clip_planes)
      if (c.node == inst.node)
        d.node_clip_planes.push_back({scene::NodeId(d.nodes.size()), c.plane});
    d.roots.push_back(scene::NodeId(d.nodes.size()));
    d.nodes.push_back(std::move(n));
  }
  out.impl_->warnings = impl_->warnings;
  return out;
}

Scene Scene::demo() {
  Scene s;
  s.impl_->scene = scene::make_demo_scene();
  return s;
}

MeshId Scene::add_mesh(const MeshArrays& mesh) {
  scene::Mesh m = api::to_internal(mesh);
  Impl& im = mutable_impl();
  im.scene.meshes.push_back(std::move(m));
  return MeshId(im.scene.meshes.size() - 1);
}

namespace {

void check_material(const scene::Scene& s, MaterialId material) {
  if (material < 1 || material > s.materials.size())
    raise("material id " + std::to_string(material) + " does not exist (the scene has ids 1 to " +
          std::to_string(s.materials.size()) + ")");
}

Mat4 checked_transform(const Matrix4& m) {
  for (float v : m)
    if (!std::isfinite(v)) raise("transform: every entry must be finite");
  return api::to_internal(m);
}

scene::Node& node_of(scene::Scene& s, ObjectId object) {
  if (object < 1 || object > s.nodes.size() || s.nodes[object - 1].mesh == scene::kNone)
    raise("object id " + std::to_string(object) + " does not exist");
  return s.nodes[object - 1];
}

}  // namespace

ObjectId Scene::add_object(MeshId mesh, MaterialId material, const Matrix4& world_from_object,
                           const std::string& name) {
  const scene::Scene& s = impl_->scene;
  if (mesh >= s.meshes.size())
    raise("mesh id " + std::to_string(mesh) + " does not exist (the scene has " +
          std::to_string(s.meshes.size()) + " meshes)");
  check_material(s, material);
  if (s.nodes.size() >= UINT32_MAX - 1) raise("too many objects");
  const Mat4 local = checked_transform(world_from_object);
  Impl& im = mutable_impl();
  scene::Node node;
  node.name = name.empty() ? im.scene.meshes[mesh].name : name;
  node.local = local;
  node.mesh = mesh;
  node.material = material - 1;
  im.scene.nodes.push_back(std::move(node));
  const auto id = scene::NodeId(im.scene.nodes.size() - 1);
  im.scene.roots.push_back(id);
  return id + 1;
}

MaterialId Scene::add_material(const Material& material) {
  scene::Material m = api::to_internal(material, impl_->scene.textures.size());
  Impl& im = mutable_impl();
  im.scene.materials.push_back(std::move(m));
  return MaterialId(im.scene.materials.size());
}

void Scene::set_material(MaterialId id, const Material& material) {
  check_material(impl_->scene, id);
  scene::Material m = api::to_internal(material, impl_->scene.textures.size());
  mutable_impl().scene.materials[id - 1] = std::move(m);
}

void Scene::set_object_material(ObjectId object, MaterialId material) {
  node_of(const_cast<scene::Scene&>(impl_->scene), object);  // checks only
  check_material(impl_->scene, material);
  node_of(mutable_impl().scene, object).material = material - 1;
}

void Scene::set_object_transform(ObjectId object, const Matrix4& world_from_object) {
  node_of(const_cast<scene::Scene&>(impl_->scene), object);  // checks only
  const Mat4 local = checked_transform(world_from_object);
  node_of(mutable_impl().scene, object).local = local;
}

namespace {

scene::ClipPlane to_internal(const ClipPlane& p) {
  return {{p.plane[0], p.plane[1], p.plane[2], p.plane[3]},
          p.eye_space ? scene::ClipSpace::Eye : scene::ClipSpace::World};
}

}  // namespace

void Scene::set_clip_planes(const std::vector<ClipPlane>& planes) {
  scene::Scene s = impl_->scene;  // checked on a copy: a refused call changes nothing
  s.clip_planes.clear();
  for (const ClipPlane& p : planes) s.clip_planes.push_back(to_internal(p));
  api::take(scene::check_clip_planes(s));
  mutable_impl().scene.clip_planes = std::move(s.clip_planes);
}

void Scene::set_object_clip_planes(ObjectId object, const std::vector<ClipPlane>& planes) {
  node_of(const_cast<scene::Scene&>(impl_->scene), object);  // checks only
  const auto node = scene::NodeId(object - 1);
  std::vector<scene::NodeClipPlane> list;
  for (const scene::NodeClipPlane& n : impl_->scene.node_clip_planes)
    if (n.node != node) list.push_back(n);
  for (const ClipPlane& p : planes) list.push_back({node, to_internal(p)});
  scene::Scene s;  // only what check_clip_planes reads
  s.nodes = impl_->scene.nodes;
  s.clip_planes = impl_->scene.clip_planes;
  s.node_clip_planes = list;
  api::take(scene::check_clip_planes(s));
  mutable_impl().scene.node_clip_planes = std::move(list);
}

TextureId Scene::add_texture(const ImageData& image) {
  scene::Texture t = api::to_internal(image);
  Impl& im = mutable_impl();
  im.scene.textures.push_back(std::move(t));
  return TextureId(im.scene.textures.size() - 1);
}

void Scene::add_light(const Light& light) {
  scene::Light l = api::to_internal(light);
  mutable_impl().scene.lights.push_back(l);
}

void Scene::clear_lights() {
  mutable_impl().scene.lights.clear();
}

void Scene::set_camera(const Camera& camera) {
  scene::Camera c = api::to_internal(camera);
  mutable_impl().scene.camera = c;
}

Camera Scene::camera() const {
  const scene::Scene& s = impl_->scene;
  return api::to_public(s.camera, float(s.image.width) / float(s.image.height));
}

void Scene::set_image_size(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSize || height > kMaxImageSize)
    raise("image size " + std::to_string(width) + "x" + std::to_string(height) +
          " must be between 1 and " + std::to_string(kMaxImageSize) + " per side");
  Impl& im = mutable_impl();
  im.scene.image.width = width, im.scene.image.height = height;
}

namespace {

Color checked_color(Float3 c, const char* what) {
  for (float v : c)
    if (!(v >= 0) || !std::isfinite(v))
      raise(std::string(what) + " must be finite and not negative");
  return api::to_internal(c);
}

}  // namespace

void Scene::set_background(Float3 linear_rgb) {
  const Color c = checked_color(linear_rgb, "background");
  mutable_impl().scene.image.background = c;
}

void Scene::set_ambient_light(Float3 linear_rgb) {
  const Color c = checked_color(linear_rgb, "ambient light");
  mutable_impl().scene.ambient_light = c;
}

void Scene::set_environment(Float3 radiance) {
  const Color c = checked_color(radiance, "environment");
  Impl& im = mutable_impl();
  im.scene.environment = c;
  im.scene.environment_map.reset();
}

void Scene::set_environment_map(const ImageData& image, float intensity, float rotation_deg) {
  scene::EnvironmentMap e = api::to_environment(image, intensity, rotation_deg);
  mutable_impl().scene.environment_map = std::move(e);
}

std::vector<Camera> load_views(const std::string& path, float aspect, const LoadLimits& limits,
                               std::vector<std::string>* warnings) {
  if (!(aspect > 0) || !std::isfinite(aspect)) raise("load_views: the aspect must be positive");
  auto views = io::load_views_file(path, api::to_internal(limits), warnings);
  if (!views) raise(views.error());
  std::vector<Camera> out;
  for (const scene::Camera& c : *views) out.push_back(api::to_public(c, aspect));
  return out;
}

}  // namespace candela
