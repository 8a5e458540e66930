// The scene file's "environment" as a map: {"map": file, "intensity"?, "rotation_deg"?} in, a
// decoded scene::EnvironmentMap out. The file is resolved against the scene file's folder and
// decoded here, so a missing or undecodable map fails the load.
#include <filesystem>

#include "io/environment_file.h"
#include "io/scene_json.h"

namespace candela::io::scene_json {

using scene::MaterialId;
using scene::MeshId;
using scene::NodeId;

std::string resolve(const std::string& base_dir, const std::string& file) {
  const std::filesystem::path p(file);
  if (p.is_absolute() || base_dir.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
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
  auto m = load_environment_map(resolve(c.base_dir, name));
  if (!m) return fail(join(path, "map"), m.error().to_string());
  m->intensity = intensity;
  m->rotation_deg = rotation;
  return std::move(*m);
}

}  // namespace candela::io::scene_json
