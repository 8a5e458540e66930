// Fuzz target: texture images (io/texture_file.h, load_texture_from_memory over stb_image): the
// declared-size checks against the data and the budget, PNG, JPEG and the other formats stb
// reads, 8 and 16 bits, sRGB or linear (the first byte's low bit), the mip chain.
#include "fuzz_util.h"
#include "io/texture_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace candela;
  Budget budget(fuzz::fuzz_limits());
  const bool srgb = size == 0 || (data[0] & 1) == 0;
  (void)io::load_texture_from_memory(data, size, "fuzz.png", srgb, 0, 0, &budget);
  return 0;
}
