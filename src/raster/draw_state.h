// What every stage needs to know about one draw (one mesh instance): its material, shading
// frequency, varying layout and textures. Triangles refer to their draw by index
// (TriangleSetup::draw).
#pragma once
#include <cstdint>
#include <optional>
#include <span>

#include "scene/scene.h"
#include "shading/phong.h"
#include "shading/toon.h"

namespace candela::raster {

// Varying layouts (the one place they are defined), in this order, each only when needed:
//   colour (3)    Unlit: base colour; Flat: the face's lit colour; Gouraud: the vertex's lit
//                 colour. Absent in Phong.
//   position (3)  view space; Phong, or AOVs that need the surface point
//   normal (3)    view space; Phong, or AOVs that need the normal
//   base (3)      material colour times vertex colour; Phong, or the albedo AOV
//   uv (2)        when a texture is sampled, or the uv AOV
//   object (3)    object-space position, when the material has a checker (shading/checker.h);
//                 the colour and base varyings then hold the vertex colour alone, and the
//                 checker's colour multiplies them per pixel
struct VaryingLayout {
  int count = 3;
  int color = 0;             // lit (Flat, Gouraud) or base (Unlit) colour; -1 in Phong
  int position = -1;         // Phong: view-space position
  int normal = -1;           // Phong: view-space normal
  int base = -1;             // Phong: base colour (material times vertex colour)
  int uv = -1;               // texture coordinates, when a texture is used
  int object_position = -1;  // object space, for the procedural checker
};

struct LayoutNeeds {
  bool textured = false, geometry = false, albedo = false, uv = false, checker = false;
};

inline VaryingLayout make_layout(scene::ShadingMode mode, LayoutNeeds needs) {
  VaryingLayout l;
  l.count = 0;
  const bool phong = mode == scene::ShadingMode::Phong;
  const auto take = [&](int n) {
    const int at = l.count;
    l.count += n;
    return at;
  };
  l.color = phong ? -1 : take(3);
  l.position = phong || needs.geometry ? take(3) : -1;
  l.normal = phong || needs.geometry ? take(3) : -1;
  l.base = phong || needs.albedo ? take(3) : -1;
  l.uv = needs.textured || needs.uv ? take(2) : -1;
  l.object_position = needs.checker ? take(3) : -1;
  return l;
}

struct DrawState {
  const scene::Material* material = nullptr;
  scene::PhongModel phong;  // the terms the material is shaded with (shading::phong_model)
  scene::ShadingMode shading = scene::ShadingMode::Phong;
  VaryingLayout layout;
  int num_varyings = 3;
  bool orthographic = false;  // view direction is +z everywhere instead of toward the eye
  bool blend = false;         // alpha-blended: drawn after the opaque pass, back to front
  bool mask = false;          // alpha-tested against material->alpha_cutoff
  const scene::Texture* color_texture = nullptr;
  const scene::Texture* emissive_texture = nullptr;
  const scene::Texture* normal_texture = nullptr;  // Phong only: needs the per-pixel normal
  // Phong only (per-pixel lighting): per-fragment specular terms and ambient occlusion of a
  // metal-roughness material (`metal_roughness`, else null).
  const scene::MetalRoughnessModel* metal_roughness = nullptr;
  const scene::Texture* metallic_roughness_texture = nullptr;
  const scene::Texture* occlusion_texture = nullptr;
  // Toon shading (shading/toon.h): the material's own ToonModel, or the one --npr toon makes of
  // its Phong terms; replaces the Phong (and glTF) lighting at every shading frequency.
  std::optional<scene::ToonModel> toon;
  uint32_t node = 0;
  uint32_t material_index = 0;
};

// The draw's lighting with its own terms (Phong or toon) at p with normal n, toward v.
inline Color lit_color(const DrawState& d, Color base, Vec3 p, Vec3 n, Vec3 v,
                       std::span<const shading::ShadingLight> lights, Color ambient) {
  if (d.toon) return shading::toon(*d.toon, base, p, n, v, lights, ambient);
  return shading::phong(d.phong, base, p, n, v, lights, ambient);
}

}  // namespace candela::raster
