// Radiance RGBE (.hdr) decoding, strict: the bytes of a file in, float RGB texels (rows top to
// bottom) out, or an Error naming the file and what is wrong. Unlike a lenient decoder, which
// fills missing data with black, a header that lies about the image size, truncated scanlines
// and run-length data that overruns its scanline are errors: a partially decoded map is never
// used. The format (Greg Ward, "Real Pixels", Graphics Gems II; the Radiance file format notes):
// "#?RADIANCE" (or "#?RGBE"), header lines up to an empty line with FORMAT=32-bit_rle_rgbe, the
// resolution "-Y H +X W" (rows top to bottom, the only orientation accepted), then H scanlines,
// each flat RGBE quadruples or, for 8 <= W < 32768, the adaptive run-length encoding (2, 2, W
// high, W low, then the four channels one after another as runs and literal spans).
// RGBE to float as stb_image does it (byte * 2^(e - 136)), so the pictures do not change.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/limits.h"
#include "core/result.h"
#include "core/vec.h"

namespace candela::io {

struct HdrImage {
  int width = 0, height = 0;
  std::vector<Color> texels;  // width * height, top row first
};

// True when the bytes start with the Radiance signature.
bool is_radiance_hdr(std::string_view bytes);

// The size is checked against kMaxEnvironmentWidth x kMaxEnvironmentHeight, against the bytes
// present (a scanline needs at least its run-length minimum) and the budget before allocating.
Result<HdrImage> decode_radiance_hdr(std::string_view bytes, const std::string& name,
                                     Budget& budget);

}  // namespace candela::io
