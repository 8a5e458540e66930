// Meshes from arrays, as trimesh, Open3D and numpy hold them: positions (N x 3 floats),
// triangles (M x 3 vertex indices, counter-clockwise front faces), and optional per-vertex
// normals (N x 3), texture coordinates (N x 2, v up: see texture.h) and colours (N x 3 or N x 4
// linear RGB(A), multiplying the material's base colour). The scene copies them.
#pragma once
#include <cstdint>
#include <span>
#include <string>

namespace candela {

struct MeshArrays {
  std::span<const float> positions{};   // 3 N
  std::span<const uint32_t> indices{};  // 3 M
  std::span<const float> normals{};     // 3 N or empty: face normals (flat shading)
  std::span<const float> uvs{};         // 2 N or empty
  std::span<const float> colors{};      // 3 N or 4 N (color_channels) or empty
  int color_channels = 3;
  std::string name{};
};

}  // namespace candela
