// Matrix helpers of candela/types.h, through core's Mat4 (row-major, column points).
#include <candela/types.h>

#include <cmath>

#include "core/mat4.h"
#include "render/convert.h"
#include "render/errors.h"

namespace candela {

Matrix4 translation(Float3 o) {
  return {1, 0, 0, o[0], 0, 1, 0, o[1], 0, 0, 1, o[2], 0, 0, 0, 1};
}

Matrix4 scaling(Float3 f) {
  return {f[0], 0, 0, 0, 0, f[1], 0, 0, 0, 0, f[2], 0, 0, 0, 0, 1};
}

Matrix4 rotation(Float3 axis, float degrees) {
  const Vec3 a = api::to_internal(axis);
  if (!(length(a) > 0) || !is_finite(a) || !std::isfinite(degrees))
    api::raise("rotation: the axis must be finite and not zero, the angle finite");
  const Vec3 u = normalize(a);
  const float r = radians(degrees), c = std::cos(r), s = std::sin(r), k = 1 - c;
  // Rodrigues' rotation formula.
  return {c + u.x * u.x * k,
          u.x * u.y * k - u.z * s,
          u.x * u.z * k + u.y * s,
          0,
          u.y * u.x * k + u.z * s,
          c + u.y * u.y * k,
          u.y * u.z * k - u.x * s,
          0,
          u.z * u.x * k - u.y * s,
          u.z * u.y * k + u.x * s,
          c + u.z * u.z * k,
          0,
          0,
          0,
          0,
          1};
}

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  return api::to_public(api::to_internal(a) * api::to_internal(b));
}

}  // namespace candela
