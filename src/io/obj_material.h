// OBJ materials, for the OBJ loader (io/obj.cpp); not a public interface of io/:
// - the MTL reader tinyobjloader calls for each mtllib: the file is resolved against the OBJ's
//   folder by the folder rule (io/file_access.h; tinyobjloader's own reader splits its search
//   path on ':' and so loses the MTL of a folder named "a:b", and opens whatever it is given) and
//   read through the checked reader, its byte-order mark removed;
// - the MTL values mapped onto a scene Material (obj.h's header comment has the mapping);
// - map_Kd textures, resolved by the same rule and decoded once per file.
#pragma once
#include <tiny_obj_loader.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/limits.h"
#include "io/scene_file.h"
#include "scene/scene.h"

namespace candela::io::obj_detail {

class MtlReader : public tinyobj::MaterialReader {
 public:
  MtlReader(std::string obj_path, const LoadOptions& options, Budget& budget);
  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* material_map, std::string* warn,
                  std::string* err) override;
  // The first refusal (a reference outside the folder, a special file, over a limit): the load
  // fails with it. A missing file is only a warning (the default material is used).
  const std::optional<Error>& refused() const { return refused_; }

 private:
  std::string obj_path_, folder_;
  const LoadOptions& options_;
  Budget& budget_;
  std::optional<Error> refused_;
};

scene::Material to_material(const tinyobj::material_t& t);

// The sRGB colour texture `name` written in the OBJ's material `key` (e.g. "map_Kd"), decoded
// once per path and appended to scene.textures. A missing or undecodable file is a warning and
// a magenta texture; a refused reference is an Error.
Result<scene::TextureRef> color_texture(scene::Scene& scene,
                                        std::map<std::string, scene::TextureId>& cache,
                                        const std::string& obj_path, const std::string& name,
                                        const std::string& key, const LoadOptions& options,
                                        LoadStats& stats, Budget& budget);

}  // namespace candela::io::obj_detail
