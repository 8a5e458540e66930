// Texture images from files or memory (PNG, JPEG, ... through stb_image) into scene::Texture:
// four channels, rows bottom to top, mip chain built; 8-bit images stored as their bytes
// (Srgb8 for colour textures, srgb = true, decoded at lookup; Unorm8 for data maps: normal,
// metal-roughness), 16-bit ones as linear half floats (scene/texture.h).
// Before anything is decoded, the size the header declares is checked against
// Limits::max_texture_size, against the data present (a PNG cannot hold more than deflate's
// 1032:1 of its bytes, a JPEG needs at least a bit per 8x8 block) and against the memory budget
// (stb_image's buffer, the stored texels and the mip chain).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/limits.h"
#include "core/result.h"
#include "scene/texture.h"

namespace candela::io {

// Errors name the file: missing, not a regular file, undecodable, too large, truncated.
// budget: the load's (null: a fresh one with the default limits).
Result<scene::Texture> load_texture(const std::string& path, bool srgb, Budget* budget = nullptr);

// The same from an encoded image in memory; `name` names it in errors and becomes the
// texture's name. expected_width/height, when positive, must match the decoded size (a glTF
// image that declares its size), or it is an error.
Result<scene::Texture> load_texture_from_memory(const uint8_t* data, size_t size,
                                                const std::string& name, bool srgb,
                                                int expected_width = 0, int expected_height = 0,
                                                Budget* budget = nullptr);

// A 1x1 magenta texture: what a material gets for a missing or undecodable texture.
scene::Texture missing_texture(const std::string& name);

}  // namespace candela::io
