// Mat4 arithmetic and the modelling transforms. Row-major storage, column vectors (p' = M p).
// Rotations follow Rodrigues' formula (right-handed, degrees); the inverse is the adjugate over
// the determinant in double; normals use the inverse transpose of the upper 3x3.
#include "core/mat4.h"

#include <algorithm>
#include <cmath>

namespace candela {

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a.m[i][k] * b.m[k][j];
      r.m[i][j] = s;
    }
  return r;
}

Mat4 transpose(const Mat4& a) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.m[i][j] = a.m[j][i];
  return r;
}

std::optional<Mat4> inverse(const Mat4& a) {
  // Cofactor expansion in double, so that large scene scales keep their precision.
  double m[16], inv[16];
  for (int i = 0; i < 16; ++i) m[i] = a.m[i / 4][i % 4];
  inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] +
           m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
  inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] -
           m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
  inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] +
           m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
  inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] -
            m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
  inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] -
           m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
  inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] +
           m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
  inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] -
           m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
  inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] +
            m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
  inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] +
           m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
  inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] -
           m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
  inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] +
            m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
  inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] -
            m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
  inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] -
           m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
  inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] +
           m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
  inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] -
            m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
  inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] +
            m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
  const double det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
  // Singular when |det| is round-off relative to Hadamard's bound |det| <= prod |row_i|: an
  // exactly singular float matrix leaves |det| of about 1e-16 times the bound here, never 0.
  // The test is invariant to scaling rows, so scale(1e-10) stays invertible.
  constexpr double kMinDetRatio = 1e-12;
  double hadamard = 1;
  for (int i = 0; i < 4; ++i)
    hadamard *= std::sqrt(m[4 * i] * m[4 * i] + m[4 * i + 1] * m[4 * i + 1] +
                          m[4 * i + 2] * m[4 * i + 2] + m[4 * i + 3] * m[4 * i + 3]);
  if (!(std::fabs(det) > kMinDetRatio * hadamard)) return std::nullopt;  // also NaN
  Mat4 r;
  for (int i = 0; i < 16; ++i) r.m[i / 4][i % 4] = static_cast<float>(inv[i] / det);
  for (const auto& row : r.m)
    for (float v : row)
      if (!std::isfinite(v)) return std::nullopt;
  return r;
}

Mat4 translate(Vec3 t) {
  Mat4 r;
  r.m[0][3] = t.x;
  r.m[1][3] = t.y;
  r.m[2][3] = t.z;
  return r;
}

Mat4 scale(Vec3 s) {
  Mat4 r;
  r.m[0][0] = s.x;
  r.m[1][1] = s.y;
  r.m[2][2] = s.z;
  return r;
}

Mat4 rotate_axis_angle(Vec3 axis, float angle_deg) {
  const Vec3 a = normalize(axis);
  const float c = std::cos(radians(angle_deg)), s = std::sin(radians(angle_deg)), t = 1 - c;
  Mat4 r;
  r.m[0][0] = t * a.x * a.x + c;
  r.m[0][1] = t * a.x * a.y - s * a.z;
  r.m[0][2] = t * a.x * a.z + s * a.y;
  r.m[1][0] = t * a.x * a.y + s * a.z;
  r.m[1][1] = t * a.y * a.y + c;
  r.m[1][2] = t * a.y * a.z - s * a.x;
  r.m[2][0] = t * a.x * a.z - s * a.y;
  r.m[2][1] = t * a.y * a.z + s * a.x;
  r.m[2][2] = t * a.z * a.z + c;
  return r;
}

Mat4 rotate_euler_xyz(Vec3 angles_deg) {
  return rotate_axis_angle({0, 0, 1}, angles_deg.z) * rotate_axis_angle({0, 1, 0}, angles_deg.y) *
         rotate_axis_angle({1, 0, 0}, angles_deg.x);
}

Vec3 transform_point(const Mat4& m, Vec3 p) {
  const Vec4 r = m * Vec4{p.x, p.y, p.z, 1};
  if (r.w != 1 && r.w != 0) return r.xyz() / r.w;
  return r.xyz();
}

Vec3 transform_vector(const Mat4& m, Vec3 v) {
  return (m * Vec4{v.x, v.y, v.z, 0}).xyz();
}

Mat4 normal_matrix(const Mat4& m) {
  Mat4 upper = m;
  for (int i = 0; i < 3; ++i) upper.m[i][3] = upper.m[3][i] = 0;
  upper.m[3][3] = 1;
  const auto inv = inverse(upper);
  return inv ? transpose(*inv) : Mat4::identity();
}

float max_scale(const Mat4& m) {
  // The spectral norm is sqrt(largest eigenvalue of A^T A); Gershgorin's bound on A^T A is
  // safe for any 3x3 and exact for rotation-times-axis-scale matrices (A^T A is diagonal).
  float ata[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      ata[i][j] = 0;
      for (int k = 0; k < 3; ++k) ata[i][j] += m.m[k][i] * m.m[k][j];
    }
  float bound = 0;
  for (const auto& row : ata)
    bound = std::max(bound, std::fabs(row[0]) + std::fabs(row[1]) + std::fabs(row[2]));
  return std::sqrt(bound);
}

}  // namespace candela
