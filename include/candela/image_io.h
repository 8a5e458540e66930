// Writing pictures and AOVs to files. Errors (an unwritable folder, an extension candela does
// not write) throw candela::Exception naming the file.
#pragma once
#include <candela/export.h>
#include <candela/frame.h>
#include <candela/texture.h>

#include <string>
#include <vector>

namespace candela {

// The frame's colour by the file's extension: .png and .jpg/.jpeg the 8-bit sRGB view
// (to_srgb8), .exr linear float RGB, .npy linear float (H, W, 3). Anything else is refused.
CANDELA_API void write_color(const Frame& frame, const std::string& path);

// The AOVs: PATH.exr one layered float EXR (depth.Z, distance.Z, normal.X/Y/Z, normal_view.*,
// object_id.id, triangle_id.id, material_id.id, mask.A, albedo.R/G/B, uv.U/V, overdraw.N, and
// the linear colour R, G, B; ids exact up to 2^24); otherwise PATH is a prefix of one NumPy file
// per AOV (PATH_depth.npy, ...; ids as uint32) and, for ids and the mask, a 16-bit PNG beside.
// Returns the files written.
CANDELA_API std::vector<std::string> write_aovs(const Frame& frame, const std::string& path);

// An 8-bit image (1 to 4 channels, top row first) by extension: .png, .jpg/.jpeg; a float
// image: .exr, .npy (and .png/.jpg encoded as sRGB after clamping to [0, 1]).
CANDELA_API void write_image(const std::string& path, const ImageData& image);

// The extensions write_color accepts, for messages: ".png, .jpg, .jpeg, .exr, .npy".
CANDELA_API const char* color_extensions();

}  // namespace candela
