// Texture sampling: a Texture (mip chain, RGBA in its storage format, rows bottom to top:
// scene/texture.h; each texel decoded to linear before it is filtered), a TextureRef (wrap
// modes, filter, uv transform) and uv in, a linear RGBA value out. Follows OpenGL's rules
// (GL 4.6 core, section 8.14): nearest picks the texel containing uv, bilinear blends the four
// texels around uv - half a texel, trilinear blends the two mip levels around lambda = log2 rho,
// with rho the larger screen-space derivative length in texels of level 0. Wrap modes act on
// integer texel indices (repeat, mirrored repeat with period 2n, clamp to edge).
// KHR_texture_transform: uv' = T * R * S * uv with R = [[cos r, -sin r], [sin r, cos r]]
// (the extension's matrix; the glTF importer converts transforms to our v-up convention).
#include "shading/texture.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace candela::shading {
namespace {

constexpr scene::Texel kMagenta{1, 0, 1, 1};
// Texel coordinates beyond this are clamped before conversion to integers (no overflow);
// repeating textures lose all precision far before that anyway.
constexpr double kMaxCoord = 1e9;

int64_t wrap_index(int64_t i, int64_t n, scene::Wrap mode) {
  switch (mode) {
    case scene::Wrap::Repeat:
      return ((i % n) + n) % n;
    case scene::Wrap::MirroredRepeat: {
      const int64_t k = ((i % (2 * n)) + 2 * n) % (2 * n);
      return k < n ? k : 2 * n - 1 - k;
    }
    case scene::Wrap::Clamp:
      break;
  }
  return std::clamp<int64_t>(i, 0, n - 1);
}

int64_t floor_index(double x) {
  return static_cast<int64_t>(std::floor(std::clamp(x, -kMaxCoord, kMaxCoord)));
}

// srgb8: the decoding table (linear_from_srgb8_table), looked up once per sample.
scene::Texel texel(const scene::MipLevel& l, int64_t i, int64_t j, const float* srgb8) {
  return scene::texel_at(
      l, static_cast<size_t>(j) * static_cast<size_t>(l.width) + static_cast<size_t>(i), srgb8);
}

scene::Texel mix(const scene::Texel& a, const scene::Texel& b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t,
          a.a + (b.a - a.a) * t};
}

scene::Texel sample_nearest(const scene::MipLevel& l, const scene::TextureRef& ref, Vec2 uv,
                            const float* srgb8) {
  const int64_t i = wrap_index(floor_index(double(uv.x) * l.width), l.width, ref.wrap_s);
  const int64_t j = wrap_index(floor_index(double(uv.y) * l.height), l.height, ref.wrap_t);
  return texel(l, i, j, srgb8);
}

scene::Texel sample_bilinear(const scene::MipLevel& l, const scene::TextureRef& ref, Vec2 uv,
                             const float* srgb8) {
  const double x = double(uv.x) * l.width - 0.5, y = double(uv.y) * l.height - 0.5;
  const int64_t i0 = floor_index(x), j0 = floor_index(y);
  const float fx = static_cast<float>(std::clamp(x, -kMaxCoord, kMaxCoord) - double(i0));
  const float fy = static_cast<float>(std::clamp(y, -kMaxCoord, kMaxCoord) - double(j0));
  const int64_t xa = wrap_index(i0, l.width, ref.wrap_s),
                xb = wrap_index(i0 + 1, l.width, ref.wrap_s);
  const int64_t ya = wrap_index(j0, l.height, ref.wrap_t),
                yb = wrap_index(j0 + 1, l.height, ref.wrap_t);
  const scene::Texel lo = mix(texel(l, xa, ya, srgb8), texel(l, xb, ya, srgb8), fx);
  const scene::Texel hi = mix(texel(l, xa, yb, srgb8), texel(l, xb, yb, srgb8), fx);
  return mix(lo, hi, fy);
}

}  // namespace

Vec2 apply_uv_transform(const scene::UvTransform& t, Vec2 uv) {
  const float c = std::cos(t.rotation), s = std::sin(t.rotation);
  const float x = uv.x * t.scale.x, y = uv.y * t.scale.y;
  return {c * x - s * y + t.offset.x, s * x + c * y + t.offset.y};
}

float texture_lod(const scene::Texture& tex, Vec2 duv_dx, Vec2 duv_dy) {
  if (tex.levels.empty()) return 0;
  const float w = static_cast<float>(tex.levels[0].width),
              h = static_cast<float>(tex.levels[0].height);
  const float ax = duv_dx.x * w, ay = duv_dx.y * h, bx = duv_dy.x * w, by = duv_dy.y * h;
  const float rho = std::sqrt(std::max(ax * ax + ay * ay, bx * bx + by * by));
  if (!std::isfinite(rho)) return static_cast<float>(tex.levels.size() - 1);
  if (rho <= 0) return 0;  // log2(0) = -inf: magnification
  return std::log2(rho);
}

scene::Texel sample(const scene::Texture& tex, const scene::TextureRef& ref, Vec2 uv, float lod) {
  if (tex.levels.empty() || !scene::level_ok(tex.levels[0])) return kMagenta;
  if (!std::isfinite(uv.x)) uv.x = 0;
  if (!std::isfinite(uv.y)) uv.y = 0;
  const float* srgb8 = linear_from_srgb8_table().data();
  switch (ref.filter) {
    case scene::Filter::Nearest:
      return sample_nearest(tex.levels[0], ref, uv, srgb8);
    case scene::Filter::Bilinear:
      return sample_bilinear(tex.levels[0], ref, uv, srgb8);
    case scene::Filter::Trilinear:
      break;
  }
  // Levels past a malformed one are not used.
  size_t usable = 1;
  while (usable < tex.levels.size() && scene::level_ok(tex.levels[usable])) ++usable;
  const float top = static_cast<float>(usable - 1);
  const float lambda = std::isfinite(lod) ? std::clamp(lod, 0.0f, top) : (lod > 0 ? top : 0.0f);
  const size_t l0 = static_cast<size_t>(std::floor(lambda));
  const float f = lambda - static_cast<float>(l0);
  const scene::Texel a = sample_bilinear(tex.levels[l0], ref, uv, srgb8);
  if (f <= 0 || l0 + 1 >= usable) return a;
  return mix(a, sample_bilinear(tex.levels[l0 + 1], ref, uv, srgb8), f);
}

}  // namespace candela::shading
