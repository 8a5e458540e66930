// Fuzz target: Wavefront OBJ with its MTL (io/obj.h, add_obj): the pre-pass, tinyobjloader, the
// MTL reader and the folder rule, triangulation and the mesh build. The input is the OBJ text,
// optionally followed by a line "#MTL" and the text of m.mtl, which the OBJ can name
// ("mtllib m.mtl").
#include <string>

#include "fuzz_util.h"
#include "io/obj.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace candela;
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t split = input.find("\n#MTL\n");
  const std::string obj = input.substr(0, split);
  const std::string mtl = split == std::string::npos ? std::string() : input.substr(split + 6);
  const std::string obj_path =
      fuzz::put("m.obj", reinterpret_cast<const uint8_t*>(obj.data()), obj.size());
  fuzz::put("m.mtl", reinterpret_cast<const uint8_t*>(mtl.data()), mtl.size());
  scene::Scene scene;
  io::LoadStats stats;
  (void)io::add_obj(scene, obj_path, scene::kNone, fuzz::fuzz_options(), &stats);
  return 0;
}
