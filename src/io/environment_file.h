// Environment maps: an equirectangular radiance image file in (Radiance .hdr, decoded strictly
// by io/radiance_hdr; OpenEXR .exr through io/exr_decode), a scene::EnvironmentMap out (linear
// RGB, rows top to bottom as files store them). The format is chosen by the file's content, so a
// misnamed file still loads and an unknown one is refused by name. The size is checked from the
// header before any pixel is decoded: at most kMaxEnvironmentWidth x kMaxEnvironmentHeight
// (core/limits.h), within the memory budget. Errors name the file.
// write_hdr writes a Radiance .hdr (stb_image_write's RGBE encoder), for tests and scripts.
#pragma once
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/result.h"
#include "scene/scene.h"

namespace candela::io {

// budget: the load's (null: a fresh one with the default limits).
Result<scene::EnvironmentMap> load_environment_map(const std::string& path,
                                                   Budget* budget = nullptr);

// texels: width * height, top row first. Written atomically (io/atomic_write.h).
Status write_hdr(const std::string& path, int width, int height, const std::vector<Color>& texels);

}  // namespace candela::io
