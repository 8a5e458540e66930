// Environment radiance, lookup and importance sampling (see environment.h).
#include "light/environment.h"

#include <algorithm>
#include <cmath>

#include "color/color_space.h"

namespace candela::light {

Environment make_environment(Color uniform) {
  Environment e;
  e.uniform = uniform;
  e.mean = uniform;
  return e;
}

Environment make_environment(const scene::EnvironmentMap& map) {
  Environment e;
  e.has_map = true;
  e.width = map.width, e.height = map.height;
  e.texels.resize(map.texels.size());
  for (size_t i = 0; i < map.texels.size(); ++i) {
    const Color c = map.texels[i] * map.intensity;
    // A negative or non-finite texel is not radiance: black, so sampling and lookup agree.
    e.texels[i] = {std::isfinite(c.x) ? std::max(c.x, 0.0f) : 0,
                   std::isfinite(c.y) ? std::max(c.y, 0.0f) : 0,
                   std::isfinite(c.z) ? std::max(c.z, 0.0f) : 0};
  }
  const float rot = radians(map.rotation_deg);
  e.cos_rot = std::cos(rot), e.sin_rot = std::sin(rot);
  const int w = e.width, h = e.height;
  std::vector<float> f(size_t(w) * size_t(h));
  double sum[3] = {0, 0, 0}, weight = 0;
  for (int j = 0; j < h; ++j) {
    const float sin_theta = std::sin(kPi * (static_cast<float>(j) + 0.5f) / static_cast<float>(h));
    for (int i = 0; i < w; ++i) {
      float m = 0;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int jj = std::clamp(j + dj, 0, h - 1), ii = (i + di + w) % w;
          m = std::max(m, color::luminance(e.texels[size_t(jj) * size_t(w) + size_t(ii)]));
        }
      f[size_t(j) * size_t(w) + size_t(i)] = m * sin_theta;
      const Color c = e.texels[size_t(j) * size_t(w) + size_t(i)];
      sum[0] += c.x * sin_theta, sum[1] += c.y * sin_theta, sum[2] += c.z * sin_theta;
      weight += sin_theta;
    }
  }
  e.distribution = make_distribution2d(f, size_t(w), size_t(h));
  e.mean = {float(sum[0] / weight), float(sum[1] / weight), float(sum[2] / weight)};
  return e;
}

Vec2 environment_uv(const Environment& e, Vec3 w) {
  // Into the map's frame: the inverse of the rotation about +y.
  const Vec3 m{e.cos_rot * w.x - e.sin_rot * w.z, w.y, e.sin_rot * w.x + e.cos_rot * w.z};
  const float len = length(m);
  const float y = len > 0 ? std::clamp(m.y / len, -1.0f, 1.0f) : 1.0f;
  float u = 0.5f + std::atan2(m.x, -m.z) / (2 * kPi);
  if (u >= 1) u -= 1;
  if (u < 0) u += 1;
  return {u, std::acos(y) / kPi};
}

Vec3 environment_direction(const Environment& e, Vec2 uv) {
  const float phi = 2 * kPi * (uv.x - 0.5f), theta = kPi * uv.y;
  const float st = std::sin(theta);
  const Vec3 m{st * std::sin(phi), std::cos(theta), -st * std::cos(phi)};
  return {e.cos_rot * m.x + e.sin_rot * m.z, m.y, -e.sin_rot * m.x + e.cos_rot * m.z};
}

Color environment_radiance(const Environment& e, Vec3 w) {
  if (!e.has_map) return e.uniform;
  const Vec2 uv = environment_uv(e, w);
  // Texel centres sit at (i + 0.5) / width: bilinear between the four around uv.
  const float x = uv.x * static_cast<float>(e.width) - 0.5f,
              y = uv.y * static_cast<float>(e.height) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float tx = x - fx, ty = y - fy;
  const int i0 = static_cast<int>(fx), j0 = static_cast<int>(fy);
  const auto at = [&](int i, int j) {
    i = ((i % e.width) + e.width) % e.width;
    j = std::clamp(j, 0, e.height - 1);
    return e.texels[size_t(j) * size_t(e.width) + size_t(i)];
  };
  return (at(i0, j0) * (1 - tx) + at(i0 + 1, j0) * tx) * (1 - ty) +
         (at(i0, j0 + 1) * (1 - tx) + at(i0 + 1, j0 + 1) * tx) * ty;
}

bool sample_environment(const Environment& e, float u1, float u2, EnvironmentSample& out) {
  if (!e.has_map) {
    const float z = 1 - 2 * u1, r = std::sqrt(std::max(0.0f, 1 - z * z)), phi = 2 * kPi * u2;
    out.wi = {r * std::cos(phi), r * std::sin(phi), z};
    out.radiance = e.uniform;
    out.pdf = 1 / (4 * kPi);
    return true;
  }
  float pdf_uv = 0;
  const Vec2 uv = sample_continuous(e.distribution, {u1, u2}, pdf_uv);
  const float sin_theta = std::sin(kPi * uv.y);
  if (!(pdf_uv > 0) || !(sin_theta > 0)) return false;
  out.wi = environment_direction(e, uv);
  out.pdf = pdf_uv / (2 * kPi * kPi * sin_theta);
  out.radiance = environment_radiance(e, out.wi);
  return true;
}

float environment_pdf(const Environment& e, Vec3 w) {
  if (!e.has_map) return 1 / (4 * kPi);
  const Vec2 uv = environment_uv(e, w);
  const float sin_theta = std::sin(kPi * uv.y);
  if (!(sin_theta > 0)) return 0;
  return pdf(e.distribution, uv) / (2 * kPi * kPi * sin_theta);
}

}  // namespace candela::light
