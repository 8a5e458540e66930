// Texture level of detail from a ray footprint: ray cones (Akenine-Moller et al., "Texture
// Level of Detail Strategies for Real-Time Ray Tracing", Ray Tracing Gems 2019, ch. 20).
// In: the camera (its pixel's spread angle), a ray's travelled distance, and at a hit the
// surface's world-space uv derivatives dP/du, dP/dv, the texture's size and the cosine between
// ray and normal. Out: the mip level lambda to sample,
//   lambda = 0.5 log2(t_a / p_a) + log2(W / |cos|),  t_a / p_a = w h |uv area| / |world area|
// with W = width + spread * distance the cone's width at the hit. For a triangle the area ratio
// is that of its uv and world edges (the chapter's Delta); |dP/du x dP/dv| is the same ratio
// (world area per unit of uv area) and also serves the analytic shapes.
// Mirror and refraction rays keep the cone growing from the width it has at the hit with the
// same spread: the chapter's planar-surface case. A curved mirror would add 2x its curvature to
// the spread; that is left out, so footprints after curved mirrors are too small (sharper, more
// aliased textures), never blurrier.
#pragma once
#include "scene/texture.h"
#include "trace/camera_rays.h"

namespace candela::trace {

struct RayCone {
  float width = 0;   // world-space width at the ray's origin
  float spread = 0;  // radians: the width grows by spread per unit of distance
  float at(float distance) const { return width + spread * distance; }
};

// What every camera ray's cone derives from, computed once per frame: spread = the angle of one
// pixel, atan(2 tan(fov_y / 2) / height); orthographic: no spread, the width of a pixel.
struct CameraCone {
  float spread = 0, ortho_width = 0;
  Vec3 eye;
};
CameraCone make_camera_cone(const CameraRays& c);

// The cone of camera ray r: the width the pixel has where r starts (at |r.o - eye| from the
// cone's apex: 0 for rays from the eye).
inline RayCone camera_ray_cone(const CameraCone& c, const Ray& r) {
  if (c.spread == 0) return {c.ortho_width, 0};
  return {c.spread * length(r.o - c.eye), c.spread};
}

// A secondary ray leaving a hit at distance t along the incoming cone.
inline RayCone continue_cone(const RayCone& c, float t) {
  return {c.at(t), c.spread};
}

// lambda for texture `tex` at a hit where the cone is `width` wide, `cos_theta` = dot(unit ray
// direction, unit normal), and the uv derivatives (world units per unit of uv) are dpdu, dpdv.
// 0 (the finest level) for a zero-width cone; the top level for degenerate uv.
float cone_texture_lod(const scene::Texture& tex, Vec3 dpdu, Vec3 dpdv, float width,
                       float cos_theta);

}  // namespace candela::trace
