// Reflection, refraction and the Fresnel equations (see optics.h).
#include "trace/optics.h"

#include <algorithm>
#include <cmath>

namespace candela::trace {

std::optional<Vec3> refract(Vec3 d, Vec3 n, float eta) {
  const float cos_i = std::min(1.0f, -dot(d, n));
  const float sin2_t = eta * eta * std::max(0.0f, 1 - cos_i * cos_i);
  if (sin2_t >= 1) return std::nullopt;
  const float cos_t = std::sqrt(1 - sin2_t);
  return normalize(d * eta + n * (eta * cos_i - cos_t));
}

Fresnel fresnel_dielectric(float cos_i, float n_i, float n_t) {
  cos_i = std::clamp(cos_i, 0.0f, 1.0f);
  const float sin_i = std::sqrt(std::max(0.0f, 1 - cos_i * cos_i));
  const float sin_t = n_i / n_t * sin_i;
  if (sin_t >= 1) return {1, 0};
  const float cos_t = std::sqrt(std::max(0.0f, 1 - sin_t * sin_t));
  // Amplitude coefficients for light polarised parallel and perpendicular to the plane of
  // incidence.
  const float r_par = (n_t * cos_i - n_i * cos_t) / (n_t * cos_i + n_i * cos_t);
  const float r_perp = (n_i * cos_i - n_t * cos_t) / (n_i * cos_i + n_t * cos_t);
  const float t_par = 2 * n_i * cos_i / (n_t * cos_i + n_i * cos_t);
  const float t_perp = 2 * n_i * cos_i / (n_i * cos_i + n_t * cos_t);
  // Power transmittance carries the ratio of beam cross-sections and impedances.
  const float beam = cos_i > 0 ? (n_t * cos_t) / (n_i * cos_i) : 0;
  Fresnel f;
  f.reflectance = 0.5f * (r_par * r_par + r_perp * r_perp);
  f.transmittance = 0.5f * beam * (t_par * t_par + t_perp * t_perp);
  return f;
}

}  // namespace candela::trace
