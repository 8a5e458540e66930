// Fuzz target: OpenEXR environment maps (io/exr_decode.h, decode_openexr, over tinyexr): the
// version, the header and its attributes, scanline and tiled images, every compression tinyexr
// reads, channels; leaks on failed decodes are findings too (LeakSanitizer).
#include <string_view>

#include "fuzz_util.h"
#include "io/exr_decode.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace candela;
  Budget budget(fuzz::fuzz_limits());
  (void)io::decode_openexr(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.exr",
                           budget);
  return 0;
}
