// Fuzz target: views files (io/views_file.h, load_views_file): JSON, the list, each camera
// through the scene file's camera parser and matrix checks, the warnings for unknown keys.
#include <string>
#include <vector>

#include "fuzz_util.h"
#include "io/views_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace candela;
  const std::string path = fuzz::put("views.json", data, size);
  std::vector<std::string> warnings;
  (void)io::load_views_file(path, fuzz::fuzz_limits(), &warnings);
  return 0;
}
