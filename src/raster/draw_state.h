// What every stage needs to know about one draw (one mesh instance): its material, shading
// frequency, varying layout and textures. Triangles refer to their draw by index
// (TriangleSetup::draw).
#pragma once
#include <cstdint>

#include "scene/scene.h"

namespace candela::raster {

// Varying layouts (the one place they are defined):
//   Unlit, Flat, Gouraud: var[0..2] = colour (flat: the face's lit colour at all 3 vertices),
//                         then uv (2) when the material has a texture
//   Phong:                var[0..2] = view-space position, var[3..5] = view-space normal,
//                         var[6..8] = base colour, then uv (2) when textured
struct VaryingLayout {
  int count = 3;
  int color = 0;      // lit (Flat, Gouraud) or base (Unlit) colour; -1 in Phong
  int position = -1;  // Phong: view-space position
  int normal = -1;    // Phong: view-space normal
  int base = -1;      // Phong: base colour (material times vertex colour)
  int uv = -1;        // texture coordinates, when a texture is used
};

inline VaryingLayout make_layout(scene::ShadingMode mode, bool textured) {
  VaryingLayout l;
  if (mode == scene::ShadingMode::Phong) {
    l.color = -1, l.position = 0, l.normal = 3, l.base = 6, l.count = 9;
  }
  if (textured) l.uv = l.count, l.count += 2;
  return l;
}

struct DrawState {
  const scene::Material* material = nullptr;
  scene::ShadingMode shading = scene::ShadingMode::Phong;
  VaryingLayout layout;
  int num_varyings = 3;
  bool orthographic = false;  // view direction is +z everywhere instead of toward the eye
  bool blend = false;         // alpha-blended: drawn after the opaque pass, back to front
  bool mask = false;          // alpha-tested against material->alpha_cutoff
  const scene::Texture* color_texture = nullptr;
  const scene::Texture* emissive_texture = nullptr;
  uint32_t node = 0;
};

}  // namespace candela::raster
