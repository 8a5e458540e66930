// The Phong reflection model, shared by the rasterizer and the ray tracer:
//   I = ka * Ia * C + sum over lights of  L_i * (kd * max(0, N.L) * C + ks * spec * S)
//   spec = max(0, R.V)^n (Phong) or max(0, N.H)^n (Blinn-Phong, H = norm(L + V)).
// All vectors in one space of the caller's choosing (the rasterizer uses view space).
// Lights attenuate as 1 / (c + l*d + q*d^2); spot lights fade smoothly from the inner to the
// outer cone angle.
#pragma once
#include <span>
#include <vector>

#include "core/mat4.h"
#include "core/vec.h"
#include "scene/scene.h"
#include "shading/metal_roughness.h"

namespace candela::shading {

// A light prepared for shading: positions and directions in the shading space, colour times
// intensity, cosines precomputed.
struct ShadingLight {
  enum class Kind : uint8_t { Directional, Point, Spot } kind = Kind::Directional;
  Vec3 position;   // point and spot
  Vec3 to_light;   // directional: unit vector toward the light
  Vec3 spot_axis;  // spot: unit vector along which the light shines
  Color radiance;  // colour * intensity
  scene::Attenuation attenuation;
  float cos_inner = 1, cos_outer = 1;
};

// Prepares the scene's lights in the space of `space_from_world` (rigid or similarity).
std::vector<ShadingLight> prepare_lights(std::span<const scene::Light> lights,
                                         const Mat4& space_from_world);

// Radiance leaving point p with unit normal n toward the unit direction v (toward the eye) for
// a surface of base colour `base`. Normals facing away from v are used as given: callers of
// two-sided materials flip them first.
Color phong(const scene::PhongModel& m, Color base, Vec3 p, Vec3 n, Vec3 v,
            std::span<const ShadingLight> lights, Color ambient);

// The same with per-point specular terms (a metal-roughness texel) in place of the material's
// and the ambient term times `occlusion` (glTF: occlusion darkens indirect light only).
Color phong(const scene::PhongModel& m, const SpecularTerms& spec, float occlusion, Color base,
            Vec3 p, Vec3 n, Vec3 v, std::span<const ShadingLight> lights, Color ambient);

}  // namespace candela::shading
