// Fuzz target: Radiance .hdr environment maps (io/radiance_hdr.h, decode_radiance_hdr): the
// header, the resolution line, flat and run-length scanlines, truncation.
#include <string_view>

#include "fuzz_util.h"
#include "io/radiance_hdr.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace candela;
  Budget budget(fuzz::fuzz_limits());
  (void)io::decode_radiance_hdr(std::string_view(reinterpret_cast<const char*>(data), size),
                                "fuzz.hdr", budget);
  return 0;
}
