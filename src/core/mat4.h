// Mat4: 4x4 float matrices, row-major, acting on column vectors (p' = M p), so products read
// right to left: clip_from_world = clip_from_view * view_from_world. The modelling transforms of
// the lecture notes (translate, scale, rotate by axis-angle or Euler degrees) build them; normals
// go through the inverse transpose (normal_matrix).
#pragma once
#include <optional>

#include "core/vec.h"

namespace candela {

struct Mat4 {
  float m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};

  static constexpr Mat4 identity() { return {}; }
  friend bool operator==(const Mat4&, const Mat4&) = default;
};

Mat4 operator*(const Mat4& a, const Mat4& b);
inline Vec4 operator*(const Mat4& a, Vec4 v) {  // inline: the vertex stage's inner loop
  const auto row = [&](int i) {
    return a.m[i][0] * v.x + a.m[i][1] * v.y + a.m[i][2] * v.z + a.m[i][3] * v.w;
  };
  return {row(0), row(1), row(2), row(3)};
}
Mat4 transpose(const Mat4& a);
// General inverse by cofactors; empty when the matrix is singular or not finite.
std::optional<Mat4> inverse(const Mat4& a);

Mat4 translate(Vec3 t);
Mat4 scale(Vec3 s);
// Rotation by angle_deg degrees about axis (normalised here), right-handed.
Mat4 rotate_axis_angle(Vec3 axis, float angle_deg);
// Euler angles in degrees, applied about x first, then y, then z: R = Rz * Ry * Rx.
Mat4 rotate_euler_xyz(Vec3 angles_deg);

// Points take the translation (w = 1) and are divided by w when the matrix is projective.
Vec3 transform_point(const Mat4& m, Vec3 p);
// Vectors ignore translation (w = 0).
Vec3 transform_vector(const Mat4& m, Vec3 v);
// The upper 3x3 of the inverse transpose, used for normals: n' = (M^-1)^T n. Returns identity
// for singular matrices (the caller's mesh then shades with untransformed normals).
Mat4 normal_matrix(const Mat4& m);
// The largest factor by which m can stretch a length (for bounding-sphere radii).
float max_scale(const Mat4& m);

}  // namespace candela
