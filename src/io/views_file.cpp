// Views files: each entry is validated by the scene-file parser as a scene's "camera", so the
// two formats cannot drift apart.
#include "io/views_file.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/scene_file.h"

namespace candela::io {

Result<std::vector<scene::Camera>> load_views_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, 0, "cannot open file"};
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return Error{path, 0, "not valid JSON"};
  const nlohmann::json* list =
      j.is_array() ? &j : (j.is_object() && j.contains("views") ? &j["views"] : nullptr);
  if (!list || !list->is_array() || list->empty())
    return Error{path, 0, "expected {\"views\": [camera, ...]} with at least one camera"};
  std::vector<scene::Camera> cameras;
  for (size_t i = 0; i < list->size(); ++i) {
    nlohmann::json wrapper;
    wrapper["camera"] = (*list)[i];
    // OpenCV cameras carry their own image size; the scene's is irrelevant here.
    auto parsed = parse_scene_json(wrapper.dump(), path, ".");
    if (!parsed)
      return Error{path, 0, "views[" + std::to_string(i) + "]: " + parsed.error().message};
    cameras.push_back(parsed->camera);
  }
  return cameras;
}

}  // namespace candela::io
