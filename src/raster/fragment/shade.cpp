// Flat shading's face colour: the lecture notes' "one normal per polygon".
#include "raster/fragment/shade.h"

namespace candela::raster {

Color flat_face_color(const DrawState& d, Vec3 p0, Vec3 p1, Vec3 p2, Color base,
                      std::span<const shading::ShadingLight> lights, Color ambient) {
  const Vec3 centroid = (p0 + p1 + p2) / 3.0f;
  const Vec3 v = view_direction(centroid, d.orthographic);
  Vec3 n = normalize(cross(p1 - p0, p2 - p0));
  if (dot(n, v) < 0 && d.material->two_sided) n = -n;
  return lit_color(d, base, centroid, n, v, lights, ambient);
}

}  // namespace candela::raster
