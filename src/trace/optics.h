// Mirror reflection, Snell refraction and the Fresnel equations for dielectrics (Hecht, Optics,
// section 4.6; pbrt-v3 section 8.2). Directions are unit vectors; `n` is the unit normal on the
// side the incident ray comes from (dot(wi, n) > 0 where wi = -d points back along the ray).
#pragma once
#include <optional>

#include "core/vec.h"

namespace candela::trace {

// d reflected about n: d - 2 (d.n) n.
inline Vec3 reflect(Vec3 d, Vec3 n) {
  return d - n * (2 * dot(d, n));
}

// The refracted direction of unit d through a surface with unit normal n facing the incident
// side, eta = n_incident / n_transmitted; empty past the critical angle (total internal
// reflection, sin_t >= 1).
std::optional<Vec3> refract(Vec3 d, Vec3 n, float eta);

// Unpolarised Fresnel reflectance and transmittance of a dielectric interface for the cosine of
// the incident angle (> 0) and the two indices. Both are computed from their own amplitude
// coefficients (not T = 1 - R), so R + T = 1 is a checked identity. Past the critical angle
// R = 1, T = 0.
struct Fresnel {
  float reflectance = 1, transmittance = 0;
};
Fresnel fresnel_dielectric(float cos_i, float n_i, float n_t);

}  // namespace candela::trace
