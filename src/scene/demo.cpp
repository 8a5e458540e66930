// The built-in demo scene: nothing in, a complete 960x540 Scene out (ground plane, cube, sphere,
// torus, cone and cylinder; a directional, a point and a spot light; a perspective camera).
// It shows each shading mode: the cube flat, the cone Gouraud, the rest Phong with highlights.
// examples/demo.json describes the same scene value for value (a test in tests/io checks it),
// so change both together. Node transforms are T * R * S, as the scene file builds them.
#include "scene/demo.h"

#include "scene/shapes.h"

namespace candela::scene {
namespace {

MaterialId add_material(Scene& s, Material m) {
  s.materials.push_back(std::move(m));
  return static_cast<MaterialId>(s.materials.size() - 1);
}

MeshId add_mesh(Scene& s, Mesh m) {
  s.meshes.push_back(std::move(m));
  return static_cast<MeshId>(s.meshes.size() - 1);
}

void add_root(Scene& s, std::string name, MeshId mesh, MaterialId material, Vec3 t,
              Vec3 euler_deg = {}, Vec3 sc = {1, 1, 1}) {
  Node n;
  n.name = std::move(name);
  n.local = translate(t) * rotate_euler_xyz(euler_deg) * scale(sc);
  n.mesh = mesh;
  n.material = material;
  s.roots.push_back(static_cast<NodeId>(s.nodes.size()));
  s.nodes.push_back(std::move(n));
}

Material phong(std::string name, Color color, float ks, float shininess,
               ShadingMode mode = ShadingMode::Phong) {
  Material m;
  m.name = std::move(name);
  m.color = color;
  PhongModel& p = *m.phong();
  p.ka = 1;
  p.kd = 1;
  p.ks = ks;
  p.shininess = shininess;
  m.shading = mode;
  return m;
}

}  // namespace

Scene make_demo_scene() {
  Scene s;
  s.image = {960, 540, {0.05f, 0.06f, 0.09f}};
  s.camera.eye = {0, 3.2f, 9};
  s.camera.target = {0, 0.6f, 0};
  s.camera.up = {0, 1, 0};
  s.camera.projection = Projection::Perspective;
  s.camera.fov_y_deg = 40;
  s.camera.near = 0.1f;
  s.camera.far = 100;
  s.ambient_light = {0.08f, 0.08f, 0.1f};

  s.lights.push_back(DirectionalLight{{-0.4f, -1, -0.3f}, {1, 0.96f, 0.9f}, 0.8f});
  s.lights.push_back(PointLight{{3, 4, 3}, {1, 0.85f, 0.7f}, 2, {1, 0.09f, 0.032f}});
  s.lights.push_back(
      SpotLight{{-3, 5, 2}, {1.5f, -5, -2}, {0.7f, 0.8f, 1}, 3, {1, 0, 0.02f}, 15, 25});

  s.materials.push_back(Material{});  // 0: the default
  const MaterialId ground = add_material(s, phong("ground", {0.55f, 0.55f, 0.5f}, 0.05f, 8));
  const MaterialId red =
      add_material(s, phong("red_flat", {0.8f, 0.15f, 0.12f}, 0, 32, ShadingMode::Flat));
  const MaterialId blue = add_material(s, phong("blue_phong", {0.15f, 0.35f, 0.85f}, 0.6f, 64));
  Material gold_m = phong("gold_phong", {0.85f, 0.65f, 0.2f}, 0.8f, 96);
  gold_m.phong()->specular_color = {1, 0.9f, 0.6f};
  const MaterialId gold = add_material(s, gold_m);
  const MaterialId green =
      add_material(s, phong("green_gouraud", {0.2f, 0.7f, 0.3f}, 0.3f, 24, ShadingMode::Gouraud));
  const MaterialId white = add_material(s, phong("white_phong", {0.85f, 0.85f, 0.85f}, 0.5f, 48));

  add_root(s, "ground", add_mesh(s, make_plane(20, 20, 10)), ground, {0, 0, 0});
  add_root(s, "cube", add_mesh(s, make_cube(1)), red, {-2.5f, 0.5f, 0}, {0, 30, 0});
  add_root(s, "sphere", add_mesh(s, make_uv_sphere(0.7f, 48, 24)), blue, {-0.8f, 0.7f, 1.2f});
  add_root(s, "torus", add_mesh(s, make_torus(0.7f, 0.2f, 48, 24)), gold, {1, 0.9f, -0.8f},
           {70, 0, 20});
  add_root(s, "cone", add_mesh(s, make_cone(0.5f, 1.2f, 32)), green, {2.8f, 0.6f, 0.6f});
  add_root(s, "cylinder", add_mesh(s, make_cylinder(0.45f, 1.2f, 32)), white, {-1, 0.6f, -1.8f});
  return s;
}

}  // namespace candela::scene
