// Material evaluation at ray hits (see surface_shading.h).
#include "trace/surface_shading.h"

#include <cmath>

#include "shading/normal_map.h"
#include "shading/texture.h"

namespace candela::trace {
namespace {

const scene::Texture* texture_of(const scene::Scene& sc, const scene::TextureRef& ref) {
  return ref.valid() && ref.texture < sc.textures.size() ? &sc.textures[ref.texture] : nullptr;
}

// uv and the derivatives dP/du', dP/dv' in the reference's transformed coordinates
// uv' = A uv + offset: [dP/du' dP/dv'] = [dP/du dP/dv] A^-1 with A = R(rotation) S(scale).
struct TexCoords {
  Vec2 uv;
  Vec3 dpdu, dpdv;
};
TexCoords tex_coords(const scene::TextureRef& ref, const SurfacePoint& sp) {
  const scene::UvTransform& t = ref.transform;
  TexCoords c{shading::apply_uv_transform(t, sp.uv), sp.dpdu, sp.dpdv};
  if (t.rotation == 0 && t.scale.x == 1 && t.scale.y == 1) return c;
  const float co = std::cos(t.rotation), si = std::sin(t.rotation);
  // A^-1 = S^-1 R(-rotation) = [[co/sx, si/sx], [-si/sy, co/sy]]
  const float a = co / t.scale.x, b = si / t.scale.x, cc = -si / t.scale.y, d = co / t.scale.y;
  c.dpdu = sp.dpdu * a + sp.dpdv * cc;
  c.dpdv = sp.dpdu * b + sp.dpdv * d;
  return c;
}

scene::Texel lookup(const scene::Texture& tex, const scene::TextureRef& ref, const SurfacePoint& sp,
                    float cos, float cone_width, float* lod_out) {
  const TexCoords c = tex_coords(ref, sp);
  const float lod = cone_texture_lod(tex, c.dpdu, c.dpdv, cone_width, cos);
  if (lod_out) *lod_out = lod;
  return shading::sample(tex, ref, c.uv, lod);
}

// The tangent frame: t along dP/du, b along dP/dv, both made orthogonal to n. n itself when
// uv does not vary over the surface.
Vec3 normal_mapped(const scene::Texture& tex, const scene::TextureRef& ref, const SurfacePoint& sp,
                   float cos, float cone_width) {
  const TexCoords c = tex_coords(ref, sp);
  const Vec3 n = sp.ns;
  const Vec3 t = c.dpdu - n * dot(n, c.dpdu);
  if (!(dot(t, t) > 0)) return n;
  const Vec3 tu = normalize(t);
  const Vec3 b = c.dpdv - n * dot(n, c.dpdv) - tu * dot(tu, c.dpdv);
  if (!(dot(b, b) > 0)) return n;
  const float lod = cone_texture_lod(tex, c.dpdu, c.dpdv, cone_width, cos);
  const scene::Texel texel = shading::sample(tex, ref, c.uv, lod);
  Vec3 m = shading::apply_normal_map(tu, normalize(b), n, 1.0f, {texel.r, texel.g, texel.b});
  if (!is_finite(m)) return n;
  return m;
}

}  // namespace

SurfaceShading shade_textured(const TraceScene& s, const SurfacePoint& sp, Vec3 dir,
                              float cone_width) {
  const scene::Scene& sc = *s.scene;
  const scene::Material& m = sc.materials[sp.material];
  SurfaceShading out = untextured_shading(m, s.phong[sp.material], sp);
  const float cos = dot(normalize(dir), sp.ng);
  if (const scene::Texture* tex = texture_of(sc, m.color_texture)) {
    const scene::Texel t = lookup(*tex, m.color_texture, sp, cos, cone_width, &out.lod);
    out.base = out.base * Color{t.r, t.g, t.b};
    out.alpha *= t.a;
  }
  if (m.shading != scene::ShadingMode::Flat && m.shading != scene::ShadingMode::Unlit)
    if (const scene::Texture* tex = texture_of(sc, m.normal_texture))
      out.ns = normal_mapped(*tex, m.normal_texture, sp, cos, cone_width);
  if (const scene::MetalRoughnessModel* mr = m.metal_roughness()) {
    if (const scene::Texture* tex = texture_of(sc, mr->metallic_roughness_texture)) {
      // glTF: B = metallic, G = roughness, times the factors; F0 from the textured base colour.
      const scene::Texel t =
          lookup(*tex, mr->metallic_roughness_texture, sp, cos, cone_width, nullptr);
      out.metallic = mr->metallic * t.b, out.roughness = mr->roughness * t.g;
      out.spec = shading::metal_roughness_specular(out.base, out.metallic, out.roughness);
    }
    if (const scene::Texture* tex = texture_of(sc, mr->occlusion_texture))
      out.occlusion = shading::occlusion_factor(
          lookup(*tex, mr->occlusion_texture, sp, cos, cone_width, nullptr).r,
          mr->occlusion_strength);
  }
  if (const scene::Texture* tex = texture_of(sc, m.emissive_texture)) {
    const scene::Texel e = lookup(*tex, m.emissive_texture, sp, cos, cone_width, nullptr);
    out.emission = m.emissive * Color{e.r, e.g, e.b};
  }
  return out;
}

float surface_alpha(const TraceScene& s, const SurfacePoint& sp) {
  const scene::Scene& sc = *s.scene;
  const scene::Material& m = sc.materials[sp.material];
  float alpha = m.opacity;
  if (const scene::Texture* tex = texture_of(sc, m.color_texture))
    alpha *= shading::sample(*tex, m.color_texture,
                             shading::apply_uv_transform(m.color_texture.transform, sp.uv), 0)
                 .a;
  return alpha;
}

}  // namespace candela::trace
