// Texture sampling shared by both renderers: wrap modes (repeat, mirrored repeat, clamp),
// nearest, bilinear and trilinear (mipmapped) filtering, and the level of detail from
// screen-space derivatives of the texture coordinates (OpenGL's rho = max(|duv/dx|, |duv/dy|)
// in texels, lambda = log2 rho).
// Convention: u to the right, v up; (0, 0) is the lower-left corner of the image, texel (i, j)
// has its centre at ((i + 0.5) / w, (j + 0.5) / h), rows of MipLevel::texels stored bottom to
// top. glTF's uv has v down from the top: its importer flips v (v' = 1 - v) on load.
#pragma once
#include "scene/texture.h"

namespace candela::shading {

// Applies a KHR_texture_transform-style transform.
Vec2 apply_uv_transform(const scene::UvTransform& t, Vec2 uv);

// Level of detail from the derivatives of uv along x and y (in uv units per pixel).
float texture_lod(const scene::Texture& tex, Vec2 duv_dx, Vec2 duv_dy);

// Samples `tex` at uv with the reference's wrap modes and filter; lod is ignored unless the
// filter is Trilinear. A texture with no levels samples as magenta (the missing-texture colour).
scene::Texel sample(const scene::Texture& tex, const scene::TextureRef& ref, Vec2 uv, float lod);

}  // namespace candela::shading
