// Shadow rays of the Whitted integrator. In: a shadow ray from a surface point toward a light
// (t in (0, t_max); d unit toward a directional light, unnormalised to a point or spot light
// with t_max = 1). Out: the fraction of the light's radiance that reaches the point, per channel.
//   Opaque:   0 or 1 (trace::occluded: any surface blocks, glass included).
//   Filtered: every surface crossed multiplies by its material's transmitted share
//             kt (1 - kr) (kt = transparency, kr = reflectivity: the split of whitted.h), and a
//             crossing out of a medium (a back face) by exp(-absorption * distance) over the
//             stretch since the previous crossing or the ray's origin (Beer-Lambert, media do not
//             nest, as for the camera's rays). A surface of transparency 0 blocks. The ray goes
//             straight: no refraction and no Fresnel term (a straight shadow ray cannot follow
//             the refracted light, so caustics stay the path and photon tracers' business).
//             Alpha cut-outs are absent, as for occluded. After kMaxShadowCrossings surfaces
//             the light counts as blocked.
// POV-Ray's filtered shadows, without its pigment filter colour: candela's transmitted rays are
// not tinted by the surface colour either, only by absorption.
#pragma once
#include <cstdint>

#include "trace/trace_scene.h"

namespace candela::trace {

enum class ShadowMode : uint8_t { Opaque, Filtered };

constexpr int kMaxShadowCrossings = 64;

// The light fraction that reaches ray.o along ray (see above).
Color shadow_transmittance(const TraceScene& s, const Ray& ray, ShadowMode mode);

}  // namespace candela::trace
