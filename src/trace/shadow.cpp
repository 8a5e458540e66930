// Opaque and filtered shadow rays (see shadow.h).
#include "trace/shadow.h"

#include <cmath>

#include "trace/ray_offset.h"
#include "trace/surface_shading.h"

namespace candela::trace {

namespace {

// Below this every channel of the light is gone (1/65536 of it: under half an 8-bit step of
// the brightest light a picture can hold): the walk stops there.
constexpr float kShadowCutoff = 1.0f / 65536;

Color filtered(const TraceScene& s, Ray ray) {
  Color through{1, 1, 1};
  const float distance_per_t = length(ray.d);
  for (int crossing = 0; crossing < kMaxShadowCrossings; ++crossing) {
    SceneHit hit;
    if (!intersect(s, ray, hit)) return through;
    const TraceInstance& ti = s.instances[hit.instance];
    const scene::Material& m = s.scene->materials[ti.material];
    const scene::PhongModel& ph = s.phong[ti.material];
    const SurfacePoint sp = surface_point(s, ray, hit);
    const bool cut = ti.alpha_tested && surface_alpha(s, sp) < m.alpha_cutoff;
    if (!cut) {
      if (!(ph.transparency > 0)) return {};
      through = through * (ph.transparency * (1 - ph.reflectivity));
      const Color& a = ph.absorption;
      if (dot(sp.ng, ray.d) > 0 && (a.x > 0 || a.y > 0 || a.z > 0)) {  // leaving the medium
        const float d = hit.t * distance_per_t;
        through = through * Color{std::exp(-a.x * d), std::exp(-a.y * d), std::exp(-a.z * d)};
      }
      if (!(std::fmax(through.x, std::fmax(through.y, through.z)) >= kShadowCutoff)) return {};
    }
    ray.o = offset_ray_origin(sp.p, sp.p_error, sp.ng, ray.d);
    ray.t_max -= hit.t;
  }
  return {};
}

}  // namespace

Color shadow_transmittance(const TraceScene& s, const Ray& ray, ShadowMode mode) {
  // Any-hit first: an unshadowed light costs the same in both modes.
  if (!occluded(s, ray)) return {1, 1, 1};
  return mode == ShadowMode::Opaque ? Color{} : filtered(s, ray);
}

}  // namespace candela::trace
