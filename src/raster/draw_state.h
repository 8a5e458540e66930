// What every stage needs to know about one draw (one mesh instance): its material, shading
// frequency and varying layout. Triangles refer to their draw by index (TriangleSetup::draw).
#pragma once
#include <cstdint>

#include "scene/scene.h"

namespace candela::raster {

// Varying layouts (the one place they are defined):
//   Unlit, Flat, Gouraud: var[0..2] = colour (flat: the face's lit colour at all 3 vertices)
//   Phong:                var[0..2] = view-space position, var[3..5] = view-space normal,
//                         var[6..8] = base colour
constexpr int kColorVaryings = 3;
constexpr int kPhongVaryings = 9;

inline int varyings_for(scene::ShadingMode mode) {
  return mode == scene::ShadingMode::Phong ? kPhongVaryings : kColorVaryings;
}

struct DrawState {
  const scene::Material* material = nullptr;
  scene::ShadingMode shading = scene::ShadingMode::Phong;
  int num_varyings = kColorVaryings;
  bool orthographic = false;  // view direction is +z everywhere instead of toward the eye
  uint32_t node = 0;
};

}  // namespace candela::raster
