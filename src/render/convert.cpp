// Public scene types to the internal scene model (see convert.h). Materials: the common fields
// map one to one, and the public Phong and MetalRoughness models onto scene::PhongModel and
// scene::MetalRoughnessModel as they are, so a material built here renders as the same
// material loaded from a scene or glTF file.
#include "render/convert.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/fixed.h"
#include "core/srgb.h"
#include "render/errors.h"
#include "scene/camera.h"
#include "scene/texture.h"

namespace candela::api {
namespace {

bool finite(Float3 v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

void check_color(Float3 c, const char* what) {
  if (!finite(c) || c[0] < 0 || c[1] < 0 || c[2] < 0)
    raise(std::string("material: ") + what + " must be finite and not negative");
}

void check_unit(float v, const char* what) {
  if (!(v >= 0 && v <= 1)) raise(std::string("material: ") + what + " must be in [0, 1]");
}

scene::TextureRef slot(const TextureSlot& s, size_t texture_count, const char* what) {
  scene::TextureRef r;
  if (!s.valid()) return r;
  if (s.texture >= texture_count)
    raise(std::string("material: ") + what + " names texture " + std::to_string(s.texture) +
          ", but the scene has " + std::to_string(texture_count));
  r.texture = s.texture;
  const auto wrap = [](Wrap w) {
    return w == Wrap::Clamp            ? scene::Wrap::Clamp
           : w == Wrap::MirroredRepeat ? scene::Wrap::MirroredRepeat
                                       : scene::Wrap::Repeat;
  };
  r.wrap_s = wrap(s.wrap_u);
  r.wrap_t = wrap(s.wrap_v);
  r.filter = s.filter == TextureFilter::Nearest    ? scene::Filter::Nearest
             : s.filter == TextureFilter::Bilinear ? scene::Filter::Bilinear
                                                   : scene::Filter::Trilinear;
  r.transform.offset = {s.offset[0], s.offset[1]};
  r.transform.rotation = s.rotation_rad;
  r.transform.scale = {s.scale[0], s.scale[1]};
  return r;
}

}  // namespace

scene::Material to_internal(const Material& p, size_t texture_count) {
  scene::Material m;
  m.name = p.name.empty() ? "material" : p.name;
  check_color(p.base_color, "base_color");
  check_color(p.emissive, "emissive");
  check_color(p.checker_color, "checker_color");
  check_unit(p.opacity, "opacity");
  check_unit(p.alpha_cutoff, "alpha_cutoff");
  if (!(p.checker_size >= 0) || !std::isfinite(p.checker_size))
    raise("material: checker_size must be finite and not negative");
  m.color = to_internal(p.base_color);
  m.color_texture = slot(p.base_color_texture, texture_count, "base_color_texture");
  m.opacity = p.opacity;
  m.alpha_mode = p.alpha_mode == AlphaMode::Mask    ? scene::AlphaMode::Mask
                 : p.alpha_mode == AlphaMode::Blend ? scene::AlphaMode::Blend
                                                    : scene::AlphaMode::Opaque;
  m.alpha_cutoff = p.alpha_cutoff;
  m.emissive = to_internal(p.emissive);
  m.emissive_texture = slot(p.emissive_texture, texture_count, "emissive_texture");
  m.normal_texture = slot(p.normal_texture, texture_count, "normal_texture");
  m.shading = p.shading == Shading::Flat      ? scene::ShadingMode::Flat
              : p.shading == Shading::Gouraud ? scene::ShadingMode::Gouraud
              : p.shading == Shading::Unlit   ? scene::ShadingMode::Unlit
                                              : scene::ShadingMode::Phong;
  m.two_sided = p.two_sided;
  m.checker_size = p.checker_size;
  m.checker_color = to_internal(p.checker_color);
  const scene::BsdfKind bsdf = p.scattering == Scattering::Diffuse  ? scene::BsdfKind::Diffuse
                               : p.scattering == Scattering::Glossy ? scene::BsdfKind::Glossy
                               : p.scattering == Scattering::Mirror ? scene::BsdfKind::Mirror
                               : p.scattering == Scattering::Dielectric
                                   ? scene::BsdfKind::Dielectric
                                   : scene::BsdfKind::Auto;
  if (const Phong* ph = std::get_if<Phong>(&p.model)) {
    for (float v : {ph->ambient, ph->diffuse, ph->specular})
      if (!(v >= 0) || !std::isfinite(v))
        raise("material: Phong ambient, diffuse and specular must be finite and not negative");
    if (!(ph->shininess >= 0) || !std::isfinite(ph->shininess))
      raise("material: Phong shininess must be finite and not negative");
    check_color(ph->specular_color, "specular_color");
    check_color(ph->absorption, "absorption");
    check_unit(ph->reflectivity, "reflectivity");
    check_unit(ph->transparency, "transparency");
    if (!(ph->ior > 0) || !std::isfinite(ph->ior))
      raise("material: the index of refraction must be greater than 0");
    scene::PhongModel pm;
    pm.ka = ph->ambient, pm.kd = ph->diffuse, pm.ks = ph->specular, pm.shininess = ph->shininess;
    pm.specular_color = to_internal(ph->specular_color);
    pm.blinn = ph->blinn;
    pm.reflectivity = ph->reflectivity, pm.transparency = ph->transparency, pm.ior = ph->ior;
    pm.absorption = to_internal(ph->absorption);
    pm.bsdf = bsdf;
    m.model = pm;
  } else {
    const MetalRoughness& mr = std::get<MetalRoughness>(p.model);
    check_unit(mr.metallic, "metallic");
    check_unit(mr.roughness, "roughness");
    check_unit(mr.occlusion_strength, "occlusion_strength");
    check_unit(mr.transmission, "transmission");
    if (!(mr.ior >= 1) || !std::isfinite(mr.ior))
      raise("material: MetalRoughness ior must be at least 1");
    if (bsdf != scene::BsdfKind::Auto)
      raise("material: a MetalRoughness material scatters by its own model (scattering Auto)");
    scene::MetalRoughnessModel mm;
    mm.metallic = mr.metallic, mm.roughness = mr.roughness;
    mm.metallic_roughness_texture =
        slot(mr.metallic_roughness_texture, texture_count, "metallic_roughness_texture");
    mm.occlusion_texture = slot(mr.occlusion_texture, texture_count, "occlusion_texture");
    mm.occlusion_strength = mr.occlusion_strength;
    mm.transmission = mr.transmission;
    mm.ior = mr.ior;
    m.model = mm;
  }
  return m;
}

scene::Light to_internal(const Light& light) {
  const auto check = [](bool ok, const char* what) {
    if (!ok) raise(std::string("light: ") + what);
  };
  const auto attenuation = [&](Float3 a) {
    check(finite(a) && a[0] >= 0 && a[1] >= 0 && a[2] >= 0 && (a[0] > 0 || a[1] > 0 || a[2] > 0),
          "attenuation needs {constant, linear, quadratic} >= 0, not all zero");
    return scene::Attenuation{a[0], a[1], a[2]};
  };
  const auto common = [&](Float3 color, float intensity) {
    check(finite(color) && color[0] >= 0 && color[1] >= 0 && color[2] >= 0,
          "color must be finite and not negative");
    check(std::isfinite(intensity) && intensity >= 0, "intensity must be finite and not negative");
  };
  const auto direction = [&](Float3 d) {
    check(finite(d) && (d[0] != 0 || d[1] != 0 || d[2] != 0),
          "direction must be finite and not zero");
    return normalize(to_internal(d));
  };
  if (const auto* d = std::get_if<DirectionalLight>(&light)) {
    common(d->color, d->intensity);
    return scene::DirectionalLight{direction(d->direction), to_internal(d->color), d->intensity};
  }
  if (const auto* p = std::get_if<PointLight>(&light)) {
    common(p->color, p->intensity);
    check(finite(p->position), "position must be finite");
    return scene::PointLight{to_internal(p->position), to_internal(p->color), p->intensity,
                             attenuation(p->attenuation)};
  }
  const SpotLight& s = std::get<SpotLight>(light);
  common(s.color, s.intensity);
  check(finite(s.position), "position must be finite");
  check(s.inner_angle_deg >= 0 && s.inner_angle_deg <= s.outer_angle_deg && s.outer_angle_deg < 180,
        "spot angles need 0 <= inner <= outer < 180 degrees");
  scene::SpotLight l;
  l.position = to_internal(s.position);
  l.direction = direction(s.direction);
  l.color = to_internal(s.color);
  l.intensity = s.intensity;
  l.attenuation = attenuation(s.attenuation);
  l.inner_angle_deg = s.inner_angle_deg;
  l.outer_angle_deg = s.outer_angle_deg;
  return l;
}

scene::Mesh to_internal(const MeshArrays& a) {
  const std::string what = "mesh" + (a.name.empty() ? std::string() : " \"" + a.name + "\"");
  if (a.positions.size() % 3 != 0)
    raise(what + ": positions must hold 3 floats per vertex, got " +
          std::to_string(a.positions.size()) + " floats");
  if (a.indices.size() % 3 != 0)
    raise(what + ": indices must hold 3 per triangle, got " + std::to_string(a.indices.size()));
  const size_t n = a.positions.size() / 3;
  if (n > UINT32_MAX) raise(what + ": more than 2^32 vertices");
  const auto check_size = [&](size_t got, size_t per, const char* name) {
    if (got != 0 && got != n * per)
      raise(what + ": " + name + " must be empty or hold " + std::to_string(per) +
            " floats per vertex (" + std::to_string(n * per) + "), got " + std::to_string(got));
  };
  if (a.color_channels != 3 && a.color_channels != 4)
    raise(what + ": colors have 3 or 4 channels, not " + std::to_string(a.color_channels));
  check_size(a.normals.size(), 3, "normals");
  check_size(a.uvs.size(), 2, "uvs");
  check_size(a.colors.size(), size_t(a.color_channels), "colors");
  for (size_t i = 0; i < a.indices.size(); ++i)
    if (a.indices[i] >= n)
      raise(what + ": triangle " + std::to_string(i / 3) + " uses vertex " +
            std::to_string(a.indices[i]) + ", but there are " + std::to_string(n));
  scene::Mesh m;
  m.name = a.name.empty() ? "mesh" : a.name;
  m.positions.resize(n);
  for (size_t i = 0; i < n; ++i)
    m.positions[i] = {a.positions[3 * i], a.positions[3 * i + 1], a.positions[3 * i + 2]};
  if (!a.normals.empty()) {
    m.normals.resize(n);
    for (size_t i = 0; i < n; ++i)
      m.normals[i] = {a.normals[3 * i], a.normals[3 * i + 1], a.normals[3 * i + 2]};
  }
  if (!a.uvs.empty()) {
    m.uvs.resize(n);
    for (size_t i = 0; i < n; ++i) m.uvs[i] = {a.uvs[2 * i], a.uvs[2 * i + 1]};
  }
  if (!a.colors.empty()) {  // a fourth channel (alpha) is not part of the vertex colour
    const size_t c = size_t(a.color_channels);
    m.colors.resize(n);
    for (size_t i = 0; i < n; ++i)
      m.colors[i] = {a.colors[c * i], a.colors[c * i + 1], a.colors[c * i + 2]};
  }
  m.indices.assign(a.indices.begin(), a.indices.end());
  return m;
}

namespace {

// The image's size, channels and values, checked (errors name `what`).
void check_image(const ImageData& im, const char* what) {
  if (im.width < 1 || im.height < 1 || im.width > kMaxImageSize || im.height > kMaxImageSize)
    raise(std::string(what) + " size " + std::to_string(im.width) + "x" +
          std::to_string(im.height) + " must be between 1 and " + std::to_string(kMaxImageSize));
  if (im.channels < 1 || im.channels > 4)
    raise(std::string(what) + ": 1 to 4 channels, not " + std::to_string(im.channels));
  const size_t n = size_t(im.width) * size_t(im.height), c = size_t(im.channels);
  if (im.u8.empty() == im.f32.empty())
    raise(std::string(what) + ": give either 8-bit or float texels");
  const size_t got = im.u8.empty() ? im.f32.size() : im.u8.size();
  if (got != n * c)
    raise(std::string(what) + ": " + std::to_string(im.width) + "x" + std::to_string(im.height) +
          "x" + std::to_string(c) + " needs " + std::to_string(n * c) + " values, got " +
          std::to_string(got));
}

// The image's texels as linear float RGBA, top row first.
std::vector<scene::Texel> texels_of(const ImageData& im, const char* what) {
  check_image(im, what);
  const size_t n = size_t(im.width) * size_t(im.height), c = size_t(im.channels);
  std::vector<scene::Texel> out(n);
  for (size_t i = 0; i < n; ++i) {
    float v[4] = {0, 0, 0, 1};
    for (size_t k = 0; k < c; ++k) {
      if (im.u8.empty()) {
        v[k] = im.f32[i * c + k];
        if (!std::isfinite(v[k])) raise(std::string(what) + ": texels must be finite");
      } else {
        const float x = float(im.u8[i * c + k]) / 255.0f;
        const bool alpha = (c == 2 && k == 1) || k == 3;
        v[k] = im.srgb && !alpha ? linear_from_srgb(x) : x;
      }
    }
    if (c <= 2) v[3] = c == 2 ? v[1] : 1, v[1] = v[2] = v[0];
    out[i] = {v[0], v[1], v[2], v[3]};
  }
  return out;
}

}  // namespace

// 8-bit images keep their bytes (Srgb8 or Unorm8, expanded to RGBA), float ones become half
// floats (scene/texture.h); rows bottom to top (shading/texture.h).
scene::Texture to_internal(const ImageData& im) {
  scene::Texture t;
  t.name = im.name.empty() ? "texture" : im.name;
  const size_t w = size_t(im.width);
  if (!im.u8.empty() || im.f32.empty()) {
    check_image(im, "texture");
    const size_t c = size_t(im.channels), n = w * size_t(im.height);
    scene::MipLevel level;
    level.width = im.width, level.height = im.height;
    level.format = im.srgb ? scene::TexelFormat::Srgb8 : scene::TexelFormat::Unorm8;
    level.bytes.resize(4 * n);
    for (size_t i = 0; i < n; ++i) {
      uint8_t v[4] = {0, 0, 0, 255};
      for (size_t k = 0; k < c; ++k) v[k] = im.u8[i * c + k];
      if (c <= 2) v[3] = c == 2 ? v[1] : 255, v[1] = v[2] = v[0];
      const size_t row = i / w, bottom_first = (size_t(im.height) - 1 - row) * w + i % w;
      std::copy_n(v, 4, &level.bytes[4 * bottom_first]);
    }
    t.levels.push_back(std::move(level));
  } else {
    const std::vector<scene::Texel> top_first = texels_of(im, "texture");
    std::vector<scene::Texel> bottom_first(top_first.size());
    for (int row = 0; row < im.height; ++row)
      std::copy_n(&top_first[size_t(row) * w], w, &bottom_first[size_t(im.height - 1 - row) * w]);
    t.levels.push_back(
        scene::make_level(im.width, im.height, scene::TexelFormat::Half, bottom_first));
  }
  scene::build_mipmaps(t);
  return t;
}

scene::EnvironmentMap to_environment(const ImageData& im, float intensity, float rotation_deg) {
  if (!(std::isfinite(intensity) && intensity >= 0) || !std::isfinite(rotation_deg))
    raise("environment map: intensity must be finite and not negative, rotation finite");
  const std::vector<scene::Texel> t = texels_of(im, "environment map");
  scene::EnvironmentMap e;
  e.name = im.name.empty() ? "environment map" : im.name;
  e.width = im.width, e.height = im.height;
  e.texels.resize(t.size());
  for (size_t i = 0; i < t.size(); ++i) e.texels[i] = {t[i].r, t[i].g, t[i].b};
  e.intensity = intensity;
  e.rotation_deg = rotation_deg;
  return e;
}

scene::Camera to_internal(const Camera& p) {
  scene::Camera c;
  c.near = p.near;
  c.far = p.far;
  if (p.projection == Projection::OpenCv) {
    scene::OpenCvCamera cv;
    if (p.K[3] != 0 || p.K[6] != 0 || p.K[7] != 0 || p.K[8] != 1)
      raise("camera: K's last row must be (0, 0, 1) and K[1][0] = 0");
    cv.fx = p.K[0], cv.skew = p.K[1], cv.cx = p.K[2], cv.fy = p.K[4], cv.cy = p.K[5];
    cv.width = p.width, cv.height = p.height;
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) cv.camera_from_world.m[i][k] = p.R[size_t(3 * i + k)];
      cv.camera_from_world.m[i][3] = p.t[size_t(i)];
    }
    if (auto ok = scene::set_opencv(c, cv); !ok) raise(ok.error());
  } else {
    c.eye = to_internal(p.eye);
    c.target = to_internal(p.target);
    c.up = to_internal(p.up);
    c.fov_y_deg = p.fov_y_deg;
    if (p.projection == Projection::Orthographic) {
      c.projection = scene::Projection::Orthographic;
      c.ortho_window = scene::OrthoWindow{p.left, p.right, p.bottom, p.top};
      c.ortho_height = p.top - p.bottom;
    }
  }
  if (auto m = scene::camera_matrices(c, 1); !m) raise(m.error());
  return c;
}

Camera to_public(const scene::Camera& c, float aspect) {
  Camera p;
  p.near = c.near, p.far = c.far;
  p.eye = to_public(c.eye), p.target = to_public(c.target), p.up = to_public(c.up);
  p.fov_y_deg = c.fov_y_deg;
  if (c.opencv) {
    const scene::OpenCvCamera& cv = *c.opencv;
    p.projection = Projection::OpenCv;
    p.K = {cv.fx, cv.skew, cv.cx, 0, cv.fy, cv.cy, 0, 0, 1};
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) p.R[size_t(3 * i + k)] = cv.camera_from_world.m[i][k];
      p.t[size_t(i)] = cv.camera_from_world.m[i][3];
    }
    p.width = cv.width, p.height = cv.height;
  } else if (c.projection == scene::Projection::Orthographic) {
    p.projection = Projection::Orthographic;
    if (c.ortho_window) {
      p.left = c.ortho_window->left, p.right = c.ortho_window->right;
      p.bottom = c.ortho_window->bottom, p.top = c.ortho_window->top;
    } else {
      p.top = c.ortho_height / 2, p.bottom = -p.top;
      p.right = p.top * aspect, p.left = -p.right;
    }
  }
  return p;
}

Mat4 to_internal(const Matrix4& m) {
  Mat4 out;
  for (int i = 0; i < 16; ++i) out.m[i / 4][i % 4] = m[size_t(i)];
  return out;
}

Matrix4 to_public(const Mat4& m) {
  Matrix4 out;
  for (int i = 0; i < 16; ++i) out[size_t(i)] = m.m[i / 4][i % 4];
  return out;
}

}  // namespace candela::api
