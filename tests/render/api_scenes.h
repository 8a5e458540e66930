// Scenes built through the public API for the render tests: a square facing the camera, and a
// small box-and-ball scene with depth variety. Sizes are small so the suite stays quick.
#pragma once
#include <candela/candela.h>

#include <cstdint>
#include <vector>

namespace candela::test {

// The square [-1, 1]^2 at z = z0 facing +z, as two triangles: triangle 0 (below the diagonal
// from (-1,-1) to (1,1): x > y) and triangle 1 (x < y).
struct SquareMesh {
  std::vector<float> positions{-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  std::vector<uint32_t> indices{0, 1, 2, 0, 2, 3};
  std::vector<float> normals{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  std::vector<float> uvs{0, 0, 1, 0, 1, 1, 0, 1};
  MeshArrays arrays() const {
    MeshArrays a;
    a.positions = positions, a.indices = indices, a.normals = normals, a.uvs = uvs;
    a.name = "square";
    return a;
  }
};

inline Scene square_scene(float size = 2, float z0 = 0) {
  Scene s;
  const SquareMesh sq;
  const MeshId mesh = s.add_mesh(sq.arrays());
  Material m;
  m.name = "red";
  m.base_color = {0.8f, 0.2f, 0.1f};
  const MaterialId red = s.add_material(m);
  s.add_object(mesh, red, multiply(translation({0, 0, z0}), scaling({size, size, 1})), "square");
  DirectionalLight light;
  light.direction = {0, 0, -1};
  s.add_light(light);
  s.set_camera(Camera::look_at({0, 0, 5}, {0, 0, 0}));
  s.set_image_size(64, 48);
  return s;
}

// Two boxes and a sphere-like mesh at different depths over a floor, lit: every AOV varies.
inline Scene boxes_scene() {
  Scene s;
  const SquareMesh sq;
  const MeshId square = s.add_mesh(sq.arrays());
  Material floor;
  floor.name = "floor";
  floor.base_color = {0.6f, 0.6f, 0.6f};
  Material blue;
  blue.name = "blue";
  blue.base_color = {0.1f, 0.3f, 0.9f};
  const MaterialId f = s.add_material(floor), b = s.add_material(blue);
  s.add_object(square, f, multiply(rotation({1, 0, 0}, -90), scaling({4, 4, 1})), "floor");
  s.add_object(square, b, multiply(translation({-0.8f, 0.6f, 0.3f}), scaling({0.6f, 0.6f, 1})),
               "near");
  s.add_object(square, b, multiply(translation({0.9f, 0.9f, -1.5f}), rotation({0, 1, 0}, 30)),
               "far");
  PointLight light;
  light.position = {2, 4, 3};
  s.add_light(light);
  s.set_camera(Camera::look_at({0.3f, 1.6f, 4}, {0, 0.4f, 0}, {0, 1, 0}, 50));
  s.set_image_size(80, 60);
  return s;
}

}  // namespace candela::test
