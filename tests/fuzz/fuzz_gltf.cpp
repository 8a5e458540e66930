// Fuzz target: glTF 2.0 as .gltf text (io/gltf.h, load_gltf): the schema check, extensions,
// tinygltf with our file callbacks (buffers and images named by URI resolve in a private
// folder), materials, accessors and primitives, the node graph, cameras and lights, the
// automatic camera. The .glb container has its own target (fuzz_glb).
#include "fuzz_util.h"
#include "io/gltf.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace candela;
  const std::string path = fuzz::put("m.gltf", data, size);
  io::LoadStats stats;
  (void)io::load_gltf(path, fuzz::fuzz_options(), &stats);
  return 0;
}
