// The scene file's "environment" as a map: {"map": file, "intensity"?, "rotation_deg"?} in, a
// decoded scene::EnvironmentMap out. The file is resolved against the scene file's folder and
// decoded here, so a missing or undecodable map fails the load.
#include "io/environment_file.h"
#include "io/file_access.h"
#include "io/scene_json.h"

namespace candela::io::scene_json {

using scene::MaterialId;
using scene::MeshId;
using scene::NodeId;

Result<std::string> resolve(const Context& c, const std::string& file, const std::string& key) {
  auto path = resolve_reference(c.base_dir, file, c.options->allow_outside_paths, c.source, key);
  if (!path) {
    std::string why = path.error().message;  // "<key> ...": the key is said once
    if (why.rfind(key, 0) == 0) why.erase(0, key.size());
    while (!why.empty() && (why[0] == ':' || why[0] == ' ')) why.erase(0, 1);
    return fail(key, why);
  }
  return path;
}

// environment: {"map": file, "intensity"?, "rotation_deg"?}; the file is resolved against the
// scene file's folder and decoded here, so a missing or undecodable map fails the load.
Result<scene::EnvironmentMap> parse_environment_map(Context& c, const Json& j,
                                                    const std::string& path) {
  c.check_keys(j, path, {"map", "intensity", "rotation_deg"});
  const Json* file = member(j, "map");
  if (!file) return fail(path, "missing \"map\" (an .hdr or .exr file), or give a colour");
  CANDELA_TRY(const std::string name, string_value(*file, join(path, "map")));
  float intensity = 1, rotation = 0;
  CANDELA_CHECK(read_key(j, path, "intensity", intensity, nonneg));
  CANDELA_CHECK(read_key(j, path, "rotation_deg", rotation, number));
  CANDELA_TRY(const std::string map_path, resolve(c, name, join(path, "map")));
  auto m = load_environment_map(map_path, c.budget);
  if (!m) return fail(join(path, "map"), m.error().to_string());
  m->intensity = intensity;
  m->rotation_deg = rotation;
  return std::move(*m);
}

}  // namespace candela::io::scene_json
