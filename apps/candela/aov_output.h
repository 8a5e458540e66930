// Writing the AOVs of a framebuffer: one multi-layer float EXR (PATH.exr: a layer per AOV plus
// the linear colour), or separate files PATH_<aov>.npy (floats) and, for ids and the mask,
// 16-bit PNGs PATH_<aov>.png besides.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "raster/framebuffer.h"

namespace candela::app {

// "depth,distance,normal,normal_view,id,material_id,mask,albedo,uv" (or "all") to AovBits.
Result<uint32_t> parse_aov_list(const std::vector<std::string>& names);
Status write_aovs(const raster::Framebuffer& fb, const std::string& path);

}  // namespace candela::app
