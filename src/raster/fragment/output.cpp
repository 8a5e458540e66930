// The per-pixel sequence, specialised per shading mode once per triangle (not per pixel), and
// walked row by row: a 4x4 block lies inside one tile, so its pixels are four runs of four
// consecutive framebuffer slots.
#include "raster/fragment/output.h"

#include "core/fixed.h"
#include "raster/fragment/depth_test.h"
#include "raster/fragment/interpolate.h"
#include "raster/fragment/shade.h"
#include "shading/checker.h"
#include "shading/texture.h"

namespace candela::raster {
namespace {

// kPlain: a colour-carrying draw with nothing per pixel but depth and colour (no textures,
// alpha, blending, emission or AOVs): the fill-rate path, free of the branches it skips.
template <bool kPhong, bool kPlain = false>
struct PixelWriter {
  const FragmentContext& ctx;
  const DrawState& draw;
  FragmentCounters& counters;
  RowInterpolator interp;

  // Texture coordinates at pixel x of the current row, transformed, with their derivatives.
  struct Uv {
    Vec2 uv, dx, dy;
  };
  Uv texture_coordinates(int x, const float* var, const scene::TextureRef& ref) const {
    const int k = draw.layout.uv;
    Uv r;
    r.uv = {var[k], var[k + 1]};
    interp.derivatives(x, k, var[k], r.dx.x, r.dy.x);
    interp.derivatives(x, k + 1, var[k + 1], r.dx.y, r.dy.y);
    const Vec2 origin = shading::apply_uv_transform(ref.transform, {0, 0});
    r.uv = shading::apply_uv_transform(ref.transform, r.uv);
    r.dx = shading::apply_uv_transform(ref.transform, r.dx) - origin;  // linear part only
    r.dy = shading::apply_uv_transform(ref.transform, r.dy) - origin;
    return r;
  }

  scene::Texel sample_texture(const scene::Texture& tex, const scene::TextureRef& ref, int x,
                              const float* var) const {
    const Uv t = texture_coordinates(x, var, ref);
    return shading::sample(tex, ref, t.uv, shading::texture_lod(tex, t.dx, t.dy));
  }

  // The opaque surface at slot i: labels and geometry for the AOVs (layout has what they need).
  // The view-space point where pixel (x, y)'s ray meets the triangle's plane, and its distance
  // along the ray (from the eye, or from the eye's plane when orthographic).
  Vec3 exact_view_point(int x, int y, float& distance) const {
    const Framebuffer& fb = *ctx.fb;
    const float nx = (static_cast<float>(x) + 0.5f) / static_cast<float>(fb.width) * 2 - 1;
    const float ny = (static_cast<float>(y) + 0.5f) / static_cast<float>(fb.height) * 2 - 1;
    Vec3 o, d;
    scene::view_ray(ctx.view_rays, nx, ny, o, d);
    const Vec3& n = interp.t.view_normal;
    const float s = (interp.t.view_d - dot(n, o)) / dot(n, d);
    distance = s * length(d);
    return o + d * s;
  }

  void write_aovs(size_t i, int x, int y, const float* var, Color tint) const {
    AovBuffers& a = ctx.fb->aov;
    const VaryingLayout& l = draw.layout;
    if (l.position >= 0) {
      if (!a.depth.empty() || !a.distance.empty()) {
        float distance;
        const Vec3 p = exact_view_point(x, y, distance);
        if (!a.depth.empty()) a.depth[i] = -p.z;
        if (!a.distance.empty()) a.distance[i] = distance;
      }
      if (l.normal >= 0 && (!a.normal_view[0].empty() || !a.normal_world[0].empty())) {
        Vec3 n = normalize(Vec3{var[l.normal], var[l.normal + 1], var[l.normal + 2]});
        if (!interp.t.front_facing) n = -n;
        const auto put = [&](std::vector<float>* planes, Vec3 v) {
          if (!planes[0].empty()) planes[0][i] = v.x, planes[1][i] = v.y, planes[2][i] = v.z;
        };
        put(a.normal_view, n);
        put(a.normal_world, normalize(transform_vector(ctx.world_from_view, n)));
      }
    }
    if (!a.object_id.empty()) a.object_id[i] = draw.node + 1;
    if (!a.material_id.empty()) a.material_id[i] = draw.material_index + 1;
    if (!a.triangle_id.empty()) a.triangle_id[i] = interp.t.primitive + 1;
    if (!a.mask.empty()) a.mask[i] = 1;
    if (!a.albedo[0].empty() && l.base >= 0) {
      a.albedo[0][i] = var[l.base] * tint.x;
      a.albedo[1][i] = var[l.base + 1] * tint.y;
      a.albedo[2][i] = var[l.base + 2] * tint.z;
    }
    if (!a.uv[0].empty() && l.uv >= 0) a.uv[0][i] = var[l.uv], a.uv[1][i] = var[l.uv + 1];
  }

  // The fragment's colour and alpha at pixel x of the current row; false when the alpha test
  // discards it.
  [[gnu::always_inline]] bool shade(int x, const float* var, Color& c, float& alpha, Color& tint) {
    const scene::Material& m = *draw.material;
    const VaryingLayout& l = draw.layout;
    tint = {1, 1, 1};
    alpha = m.opacity;
    if (draw.color_texture) {
      const scene::Texel texel = sample_texture(*draw.color_texture, m.color_texture, x, var);
      tint = {texel.r, texel.g, texel.b};
      alpha *= texel.a;
    }
    if (l.object_position >= 0) {
      const int k = l.object_position;
      tint = tint * shading::checker_color(m, {var[k], var[k + 1], var[k + 2]});
    }
    if (draw.mask && !(alpha >= m.alpha_cutoff)) {  // alpha test, before any write
      ++counters.discarded;
      return false;
    }
    if constexpr (kPhong) {
      const Color base = Color{var[l.base], var[l.base + 1], var[l.base + 2]} * tint;
      Vec3 n = fragment_normal(draw, var, interp.t.front_facing);
      if (draw.normal_texture) {
        const Uv t = texture_coordinates(x, var, m.normal_texture);
        const scene::Texel texel =
            shading::sample(*draw.normal_texture, m.normal_texture, t.uv,
                            shading::texture_lod(*draw.normal_texture, t.dx, t.dy));
        Vec3 dp_dx, dp_dy;
        for (int k = 0; k < 3; ++k)
          interp.derivatives(x, l.position + k, var[l.position + k], dp_dx[k], dp_dy[k]);
        n = perturb_normal(n, dp_dx, dp_dy, t.dx, t.dy, {texel.r, texel.g, texel.b});
      }
      if (draw.metal_roughness && !(draw.metal_roughness->transmission > 0)) {
        // glTF: its own BRDF per pixel, metallic and roughness times the texture's B and G.
        const scene::MetalRoughnessModel& mr = *draw.metal_roughness;
        float metallic = mr.metallic, roughness = mr.roughness, ao = 1;
        if (draw.metallic_roughness_texture) {
          const scene::Texel t = sample_texture(*draw.metallic_roughness_texture,
                                                mr.metallic_roughness_texture, x, var);
          metallic *= t.b, roughness *= t.g;
        }
        if (draw.occlusion_texture)
          ao = shading::occlusion_factor(
              sample_texture(*draw.occlusion_texture, mr.occlusion_texture, x, var).r,
              mr.occlusion_strength);
        c = shade_gltf_fragment(draw, var, shading::gltf_brdf(base, metallic, roughness), base, n,
                                ao, ctx.lights, ctx.ambient);
      } else if (draw.metallic_roughness_texture || draw.occlusion_texture) {
        const scene::MetalRoughnessModel& mr = *draw.metal_roughness;
        shading::SpecularTerms spec = shading::specular_terms(draw.phong);
        float ao = 1;
        if (draw.metallic_roughness_texture) {  // B = metallic, G = roughness, times the factors
          const scene::Texel t = sample_texture(*draw.metallic_roughness_texture,
                                                mr.metallic_roughness_texture, x, var);
          spec = shading::metal_roughness_specular(base, mr.metallic * t.b, mr.roughness * t.g);
        }
        if (draw.occlusion_texture)
          ao = shading::occlusion_factor(
              sample_texture(*draw.occlusion_texture, mr.occlusion_texture, x, var).r,
              mr.occlusion_strength);
        c = shade_phong_fragment(draw, var, base, n, spec, ao, ctx.lights, ctx.ambient);
      } else {
        c = shade_phong_fragment(draw, var, base, n, ctx.lights, ctx.ambient);
      }
    } else {
      c = Color{var[l.color], var[l.color + 1], var[l.color + 2]} * tint;
    }
    if (draw.emissive_texture) {
      const scene::Texel e = sample_texture(*draw.emissive_texture, m.emissive_texture, x, var);
      c += m.emissive * Color{e.r, e.g, e.b};
    } else {
      c += m.emissive;
    }
    return true;
  }

  // Pixel (x, row) at framebuffer slot i, after begin_row(row).
  [[gnu::always_inline]] void pixel(int x, int row, size_t i) {
    Framebuffer& fb = *ctx.fb;
    const float z = interp.depth(x);
    if (!depth_passes(ctx.depth_func, z, fb.depth[i])) {
      ++counters.depth_failed;
      return;
    }
    float var[kMaxVaryings];
    interp.varyings(x, var);
    if constexpr (kPlain) {
      if (ctx.depth_write) fb.depth[i] = z;
      const int k = draw.layout.color;
      fb.r[i] = var[k], fb.g[i] = var[k + 1], fb.b[i] = var[k + 2];
      if (!fb.overdraw.empty()) ++fb.overdraw[i];
      ++counters.shaded;
      return;
    }
    Color c, tint;
    float alpha;
    if (!shade(x, var, c, alpha, tint)) return;
    if (draw.blend) {  // "over", depth tested but not written
      const float keep = 1.0f - alpha;
      c = c * alpha + Color{fb.r[i], fb.g[i], fb.b[i]} * keep;
      if (!fb.aov.mask.empty()) fb.aov.mask[i] = alpha + fb.aov.mask[i] * keep;
    } else {
      if (ctx.depth_write) fb.depth[i] = z;
      if (fb.aov.enabled) write_aovs(i, x, row, var, tint);
    }
    fb.r[i] = c.x;
    fb.g[i] = c.y;
    fb.b[i] = c.z;
    if (!fb.overdraw.empty()) ++fb.overdraw[i];
    ++counters.shaded;
  }

  // Multisampled pixel with covered-sample mask `covered`: depth per sample, one shading.
  void pixel_multisampled(int x, int row, size_t i, unsigned covered) {
    Framebuffer& fb = *ctx.fb;
    const size_t ns = static_cast<size_t>(fb.samples);
    const auto pattern = sample_pattern(fb.samples);
    const TriangleSetup& t = interp.t;
    const float zc = interp.depth(x);
    float zs[kMaxSamples];
    unsigned pass = 0;
    for (unsigned m = covered & (kCentreBit - 1u); m != 0; m &= m - 1) {
      const int s = __builtin_ctz(m);
      constexpr float kInvOne = 1.0f / kSubpixelOne;
      zs[s] = zc + t.z.a * (static_cast<float>(pattern[s].dx) * kInvOne) +
              t.z.b * (static_cast<float>(pattern[s].dy) * kInvOne);
      if (depth_passes(ctx.depth_func, zs[s], fb.sample_depth[i * ns + s]))
        pass |= 1u << s;
      else
        ++counters.depth_failed;
    }
    // The centre sample decides the AOVs and the centre depth buffer, as without MSAA.
    const bool centre = (covered & kCentreBit) && depth_passes(ctx.depth_func, zc, fb.depth[i]);
    if (pass == 0 && !centre) return;
    float var[kMaxVaryings];
    interp.varyings(x, var);
    Color c, tint;
    float alpha;
    if (!shade(x, var, c, alpha, tint)) return;
    for (unsigned m = pass; m != 0; m &= m - 1) {
      const size_t k = i * ns + static_cast<size_t>(__builtin_ctz(m));
      Color out = c;
      if (draw.blend)
        out = c * alpha + Color{fb.sample_r[k], fb.sample_g[k], fb.sample_b[k]} * (1.0f - alpha);
      else if (ctx.depth_write)
        fb.sample_depth[k] = zs[__builtin_ctz(m)];
      fb.sample_r[k] = out.x, fb.sample_g[k] = out.y, fb.sample_b[k] = out.z;
    }
    if (centre) {
      if (draw.blend) {
        if (!fb.aov.mask.empty()) fb.aov.mask[i] = alpha + fb.aov.mask[i] * (1.0f - alpha);
      } else {
        if (ctx.depth_write) fb.depth[i] = zc;
        if (fb.aov.enabled) write_aovs(i, x, row, var, tint);
      }
    }
    if (!fb.overdraw.empty()) ++fb.overdraw[i];
    ++counters.shaded;
  }
};

template <class Visit>
void with_writer(const FragmentContext& ctx, const TriangleSetup& t, FragmentCounters& counters,
                 Visit&& visit) {
  const DrawState& draw = ctx.draws[t.draw];
  const scene::Material& m = *draw.material;
  const bool plain = !draw.color_texture && !draw.emissive_texture && !draw.mask && !draw.blend &&
                     draw.layout.object_position < 0 && m.opacity == 1 && m.emissive == Color{} &&
                     !ctx.fb->aov.enabled;
  if (draw.shading == scene::ShadingMode::Phong) {
    PixelWriter<true> w{ctx, draw, counters, {t}};
    visit(w);
  } else if (plain) {
    PixelWriter<false, true> w{ctx, draw, counters, {t}};
    visit(w);
  } else {
    PixelWriter<false> w{ctx, draw, counters, {t}};
    visit(w);
  }
}

}  // namespace

void draw_blocks(const FragmentContext& ctx, const TriangleSetup& t, const BlockMask* blocks,
                 int count, FragmentCounters& counters) {
  with_writer(ctx, t, counters, [&](auto& write) {
    for (int b = 0; b < count; ++b) {
      const BlockMask& bm = blocks[b];
      counters.covered += static_cast<size_t>(__builtin_popcount(bm.mask));
      const size_t base = ctx.fb->index(bm.x, bm.y);
      for (int r = 0; r < 4; ++r) {
        const unsigned row = (bm.mask >> (4 * r)) & 0xfu;
        if (row == 0) continue;
        write.interp.begin_row(bm.y + r);
        const size_t row_base = base + size_t(r) * kTileSize;
        for (int c = 0; c < 4; ++c)
          if (row & (1u << c)) write.pixel(bm.x + c, bm.y + r, row_base + size_t(c));
      }
    }
  });
}

void draw_sample_masks(const FragmentContext& ctx, const TriangleSetup& t, const SampleMask* pixels,
                       int count, FragmentCounters& counters) {
  with_writer(ctx, t, counters, [&](auto& write) {
    int row = -1;
    for (int p = 0; p < count; ++p) {
      const SampleMask& sm = pixels[p];
      if (sm.y != row) write.interp.begin_row(row = sm.y);
      ++counters.covered;
      write.pixel_multisampled(sm.x, sm.y, ctx.fb->index(sm.x, sm.y), sm.mask);
    }
  });
}

void draw_spans(const FragmentContext& ctx, const TriangleSetup& t, std::span<const Span> spans,
                FragmentCounters& counters) {
  with_writer(ctx, t, counters, [&](auto& write) {
    for (const Span& s : spans) {
      counters.covered += static_cast<size_t>(s.x_last - s.x_first + 1);
      write.interp.begin_row(s.y);
      for (int x = s.x_first; x <= s.x_last; ++x) write.pixel(x, s.y, ctx.fb->index(x, s.y));
    }
  });
}

}  // namespace candela::raster
