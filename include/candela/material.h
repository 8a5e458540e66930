// Materials: what a surface looks like to every renderer. The common part (base colour and its
// texture, alpha, emission, normal map, sidedness) and one surface model:
//  - Phong: the lecture notes' Phong / Whitted model, I = ambient Ia C + sum_lights (diffuse
//    max(0, N.L) C + specular max(0, N.H)^shininess S), plus mirror reflection and refraction for
//    the ray tracers;
//  - MetalRoughness: glTF 2.0's metallic / roughness parameters (and textures); every renderer
//    derives its specular terms from them per pixel.
// The global-illumination renderers (path, photon, radiosity) read the same fields through
// `scattering` (Auto: transparency -> glass, reflectivity -> mirror, specular -> glossy, else
// diffuse). Area lights are emissive materials. Colours are linear RGB.
#pragma once
#include <candela/texture.h>
#include <candela/types.h>

#include <string>
#include <variant>

namespace candela {

// How often lighting is computed (the rasterizer; the ray tracers always shade per hit), or no
// lighting at all (the colour as is).
enum class Shading : uint8_t { Flat, Gouraud, Phong, Unlit };
enum class AlphaMode : uint8_t { Opaque, Mask, Blend };
enum class Scattering : uint8_t { Auto, Diffuse, Glossy, Mirror, Dielectric };

struct Phong {
  float ambient = 1;   // ka, times the scene's ambient light
  float diffuse = 1;   // kd
  float specular = 0;  // ks
  float shininess = 32;
  Float3 specular_color{1, 1, 1};
  bool blinn = true;  // the half vector N.H (Blinn-Phong); false: the reflected ray R.V
  // The ray tracers: mirror reflection, and refraction with Fresnel-weighted reflection.
  float reflectivity = 0;
  float transparency = 0;
  float ior = 1.5f;
  Float3 absorption{0, 0, 0};  // Beer-Lambert coefficient per unit length inside
};

struct MetalRoughness {
  float metallic = 0, roughness = 1;
  TextureSlot
      metallic_roughness_texture{};  // linear: B = metallic, G = roughness (times the above)
  TextureSlot occlusion_texture{};   // linear R: ambient occlusion
  float occlusion_strength = 1;
  // KHR_materials_transmission and _ior: the ray tracers refract through it.
  float transmission = 0;
  float ior = 1.5f;
};

struct Material {
  std::string name{};
  Float3 base_color{0.8f, 0.8f, 0.8f};
  TextureSlot base_color_texture{};  // multiplies base_color; its alpha multiplies opacity
  float opacity = 1;
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;  // Mask: surfaces with alpha below are absent
  Float3 emissive{0, 0, 0};   // radiance added after lighting; an area light for path/photon
  TextureSlot emissive_texture{};
  TextureSlot normal_texture{};  // tangent space
  Shading shading = Shading::Phong;
  bool two_sided = false;  // never culled; back faces lit with the flipped normal
  std::variant<Phong, MetalRoughness> model{};
  Scattering scattering = Scattering::Auto;
  // A 3D checkerboard in object space alternating base_color and checker_color (0: off).
  float checker_size = 0;
  Float3 checker_color{0.1f, 0.1f, 0.1f};
};

}  // namespace candela
