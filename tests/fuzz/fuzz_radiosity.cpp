// Fuzz target: saved radiosity solutions (io/radiosity_file.h, load_radiosity): the header,
// declared counts against the bytes left and the budget, vertices, triangles, indices.
#include "fuzz_util.h"
#include "io/radiosity_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace candela;
  const std::string path = fuzz::put("solution.rad", data, size);
  (void)io::load_radiosity(path, fuzz::fuzz_limits());
  return 0;
}
