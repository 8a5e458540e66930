// Fuzz target: the JSON scene format (io/scene_file.h, parse_scene_json) with every section,
// the value checks, the node tree, the camera's matrices and the graph-size checks. References
// to mesh and map files resolve into an empty folder.
#include <string>

#include "fuzz_util.h"
#include "io/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace candela;
  const std::string text(reinterpret_cast<const char*>(data), size);
  io::LoadStats stats;
  (void)io::parse_scene_json(text, "fuzz.json", fuzz::scratch_dir().string(), fuzz::fuzz_options(),
                             &stats);
  return 0;
}
