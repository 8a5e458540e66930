// Environment maps: an equirectangular radiance image file in (Radiance .hdr through stb_image's
// float loader, OpenEXR .exr through tinyexr), a scene::EnvironmentMap out (linear RGB, rows top
// to bottom as files store them). The size is checked from the header before any pixel is
// decoded: at most kMaxEnvironmentWidth x kMaxEnvironmentHeight. Errors name the file.
// write_hdr writes a Radiance .hdr (stb_image_write's RGBE encoder), for tests and scripts.
#pragma once
#include <string>

#include "core/result.h"
#include "scene/scene.h"

namespace candela::io {

// 16k x 8k: a 16k lat-long map is the largest in common use (1.5 GiB of float RGB).
constexpr int kMaxEnvironmentWidth = 16384;
constexpr int kMaxEnvironmentHeight = 8192;

Result<scene::EnvironmentMap> load_environment_map(const std::string& path);

// texels: width * height, top row first.
Status write_hdr(const std::string& path, int width, int height, const std::vector<Color>& texels);

}  // namespace candela::io
