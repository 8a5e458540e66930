// glTF metal-roughness materials (glTF 2.0 section 3.9, KHR_texture_transform,
// KHR_materials_transmission, KHR_materials_ior, KHR_materials_emissive_strength,
// KHR_materials_unlit) in, scene Materials (a MetalRoughnessModel each, as the file states it:
// how it is shaded is the renderers' business, shading/metal_roughness.h) and Textures out:
// - color = baseColorFactor.rgb, color_texture = baseColorTexture (decoded sRGB -> linear),
//   opacity = baseColorFactor.a; metallic, roughness = the factors; metallicRoughnessTexture
//   (linear: B = metallic, G = roughness, times the factors) -> metallic_roughness_texture;
//   occlusionTexture (linear, R, strength) -> occlusion_texture and occlusion_strength.
// - emissive = emissiveFactor (* KHR_materials_emissive_strength), emissive_texture (sRGB);
//   normal_texture = normalTexture (linear); alphaMode / alphaCutoff / doubleSided -> alpha_mode,
//   alpha_cutoff, two_sided; transmissionFactor -> transmission, ior -> ior; unlit -> Unlit.
// - Samplers: wrapS/T (REPEAT, MIRRORED_REPEAT, CLAMP_TO_EDGE); minFilter NEAREST or LINEAR (no
//   mipmaps) -> Nearest or Bilinear, a mipmap filter or none -> Trilinear.
// - KHR_texture_transform converted to our v-up uv (v_ours = 1 - v_gltf): rotation' = -rotation,
//   scale' = scale, offset' = (tx - sin(r) sy, 1 - ty - cos(r) sy).
// A texture or image that is missing or cannot be decoded is a warning and a magenta texture.
#include "io/gltf_material.h"

#include <algorithm>
#include <cmath>

#include "core/convert.h"
#include "io/texture_file.h"

namespace candela::io::gltf_detail {
namespace {

float number(const tinygltf::Value& v, float fallback) {
  if (!v.IsNumber()) return fallback;
  const double d = v.GetNumberAsDouble();
  return std::isfinite(d) && std::fabs(d) < 1e30 ? static_cast<float>(d) : fallback;
}

float factor(double v, float fallback, float lo, float hi) {
  return std::isfinite(v) ? static_cast<float>(std::clamp(v, double(lo), double(hi))) : fallback;
}

const tinygltf::Value* extension(const tinygltf::ExtensionMap& ext, const char* name) {
  auto it = ext.find(name);
  return it != ext.end() && it->second.IsObject() ? &it->second : nullptr;
}

scene::Wrap wrap_of(int mode) {
  if (mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return scene::Wrap::Clamp;
  if (mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return scene::Wrap::MirroredRepeat;
  return scene::Wrap::Repeat;
}

scene::TextureId decode_texture(MaterialContext& ctx, int texture, bool srgb) {
  const auto key = std::make_pair(texture, srgb);
  if (auto it = ctx.textures.find(key); it != ctx.textures.end()) return it->second;
  const std::string name = ctx.path + ": texture " + std::to_string(texture);
  Result<scene::Texture> tex = Error{name, 0, "does not exist"};
  const tinygltf::Model& m = ctx.model;
  if (texture >= 0 && static_cast<size_t>(texture) < m.textures.size()) {
    const int source = m.textures[static_cast<size_t>(texture)].source;
    if (source < 0 || static_cast<size_t>(source) >= m.images.size()) {
      tex = Error{name, 0, "has no image (source " + std::to_string(source) + ")"};
    } else {
      const tinygltf::Image& img = m.images[static_cast<size_t>(source)];
      const std::string img_name =
          ctx.path + ": image " + std::to_string(source) +
          (img.uri.empty() ? (img.name.empty() ? "" : " (" + img.name + ")")
                           : " (" + img.uri + ")");
      if (img.image.empty())
        tex = Error{img_name, 0, "image data is missing (file not found or refused)"};
      else
        tex = load_texture_from_memory(img.image.data(), img.image.size(), img_name, srgb, 0, 0,
                                       &ctx.budget);
    }
  }
  if (!tex && tex.error().limit && !ctx.limit_error) ctx.limit_error = tex.error();
  if (!tex) ctx.stats.warnings.push_back(tex.error().to_string() + " (using a magenta texture)");
  ctx.scene.textures.push_back(tex ? std::move(*tex) : missing_texture(name));
  const auto id = static_cast<scene::TextureId>(ctx.scene.textures.size() - 1);
  ctx.textures.emplace(key, id);
  return id;
}

scene::TextureRef texture_ref(MaterialContext& ctx, int texture, int tex_coord,
                              const tinygltf::ExtensionMap& ext, bool srgb) {
  scene::TextureRef ref;
  if (texture < 0) return ref;
  ref.texture = decode_texture(ctx, texture, srgb);
  const tinygltf::Model& m = ctx.model;
  if (static_cast<size_t>(texture) < m.textures.size()) {
    const int s = m.textures[static_cast<size_t>(texture)].sampler;
    if (s >= 0 && static_cast<size_t>(s) < m.samplers.size()) {
      const tinygltf::Sampler& sampler = m.samplers[static_cast<size_t>(s)];
      ref.wrap_s = wrap_of(sampler.wrapS);
      ref.wrap_t = wrap_of(sampler.wrapT);
      if (sampler.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST) ref.filter = scene::Filter::Nearest;
      if (sampler.minFilter == TINYGLTF_TEXTURE_FILTER_LINEAR) ref.filter = scene::Filter::Bilinear;
    }
  }
  if (const tinygltf::Value* t = extension(ext, "KHR_texture_transform")) {
    Vec2 offset{0, 0}, scale{1, 1};
    float rotation = 0;
    if (t->Has("offset") && t->Get("offset").IsArray() && t->Get("offset").ArrayLen() == 2)
      offset = {number(t->Get("offset").Get(0), 0), number(t->Get("offset").Get(1), 0)};
    if (t->Has("scale") && t->Get("scale").IsArray() && t->Get("scale").ArrayLen() == 2)
      scale = {number(t->Get("scale").Get(0), 1), number(t->Get("scale").Get(1), 1)};
    if (t->Has("rotation")) rotation = number(t->Get("rotation"), 0);
    if (t->Has("texCoord") && t->Get("texCoord").IsNumber())
      tex_coord = clamp_to_int(t->Get("texCoord").GetNumberAsDouble(), -1, 1 << 20);
    const float c = std::cos(rotation), sn = std::sin(rotation);
    ref.transform.rotation = -rotation;
    ref.transform.scale = scale;
    ref.transform.offset = {offset.x - sn * scale.y, 1 - offset.y - c * scale.y};
  }
  if (tex_coord != 0)
    ctx.stats.warnings.push_back(ctx.path + ": texture " + std::to_string(texture) +
                                 " uses TEXCOORD_" + std::to_string(tex_coord) +
                                 "; only TEXCOORD_0 is read");
  return ref;
}

}  // namespace

scene::Material convert_material(MaterialContext& ctx, const tinygltf::Material& g) {
  scene::Material m;
  m.name = g.name.empty() ? "gltf_material" : g.name;
  const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
  Color base{1, 1, 1};
  if (pbr.baseColorFactor.size() == 4) {
    base = {factor(pbr.baseColorFactor[0], 1, 0, 1), factor(pbr.baseColorFactor[1], 1, 0, 1),
            factor(pbr.baseColorFactor[2], 1, 0, 1)};
    m.opacity = factor(pbr.baseColorFactor[3], 1, 0, 1);
  }
  m.color = base;
  m.color_texture = texture_ref(ctx, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                pbr.baseColorTexture.extensions, true);
  scene::MetalRoughnessModel mr;
  mr.metallic = factor(pbr.metallicFactor, 1, 0, 1);
  mr.roughness = factor(pbr.roughnessFactor, 1, 0, 1);
  mr.metallic_roughness_texture =
      texture_ref(ctx, pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                  pbr.metallicRoughnessTexture.extensions, false);
  mr.occlusion_texture = texture_ref(ctx, g.occlusionTexture.index, g.occlusionTexture.texCoord,
                                     g.occlusionTexture.extensions, false);
  mr.occlusion_strength = factor(g.occlusionTexture.strength, 1, 0, 1);
  if (g.emissiveFactor.size() == 3)
    m.emissive = {factor(g.emissiveFactor[0], 0, 0, 1), factor(g.emissiveFactor[1], 0, 0, 1),
                  factor(g.emissiveFactor[2], 0, 0, 1)};
  if (const tinygltf::Value* e = extension(g.extensions, "KHR_materials_emissive_strength"))
    if (e->Has("emissiveStrength"))
      m.emissive *= std::max(0.0f, number(e->Get("emissiveStrength"), 1));
  m.emissive_texture = texture_ref(ctx, g.emissiveTexture.index, g.emissiveTexture.texCoord,
                                   g.emissiveTexture.extensions, true);
  m.normal_texture = texture_ref(ctx, g.normalTexture.index, g.normalTexture.texCoord,
                                 g.normalTexture.extensions, false);
  if (g.alphaMode == "MASK")
    m.alpha_mode = scene::AlphaMode::Mask;
  else if (g.alphaMode == "BLEND")
    m.alpha_mode = scene::AlphaMode::Blend;
  else if (g.alphaMode != "OPAQUE" && !g.alphaMode.empty())
    ctx.stats.warnings.push_back(ctx.path + ": material \"" + m.name + "\": unknown alphaMode \"" +
                                 g.alphaMode + "\", treated as OPAQUE");
  m.alpha_cutoff = factor(g.alphaCutoff, 0.5f, 0, 1);
  m.two_sided = g.doubleSided;
  if (const tinygltf::Value* t = extension(g.extensions, "KHR_materials_transmission"))
    mr.transmission = std::clamp(number(t->Get("transmissionFactor"), 0), 0.0f, 1.0f);
  if (const tinygltf::Value* i = extension(g.extensions, "KHR_materials_ior")) {
    const float ior = number(i->Get("ior"), 1.5f);
    mr.ior = ior >= 1 ? ior : 1.5f;
  }
  if (extension(g.extensions, "KHR_materials_unlit")) m.shading = scene::ShadingMode::Unlit;
  m.model = mr;
  return m;
}

}  // namespace candela::io::gltf_detail
