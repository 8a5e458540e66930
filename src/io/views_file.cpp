// Views files: each entry is validated by the scene-file parser as a scene's "camera", so the
// two formats cannot drift apart.
#include "io/views_file.h"

#include <nlohmann/json.hpp>

#include "io/file_access.h"
#include "io/scene_file.h"

namespace candela::io {

Result<std::vector<scene::Camera>> load_views_file(const std::string& path, const Limits& limits,
                                                   std::vector<std::string>* warnings) {
  try {
    Budget budget(limits);
    auto text = read_file(path, "views file", budget);
    if (!text) return text.error();
    if (auto ok = check_text_has_no_nul(*text, path); !ok) return ok.error();
    if (auto ok = budget.charge(saturating_mul(text->size(), kJsonTreePerTextByte), path,
                                "the JSON tree of " + format_bytes(text->size()) + " of text");
        !ok)
      return ok.error();
    const nlohmann::json j = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) return Error{path, 0, "not valid JSON"};
    const nlohmann::json* list =
        j.is_array() ? &j : (j.is_object() && j.contains("views") ? &j["views"] : nullptr);
    if (!list || !list->is_array() || list->empty())
      return Error{path, 0, "expected {\"views\": [camera, ...]} with at least one camera"};
    if (warnings && j.is_object())
      for (const auto& [key, value] : j.items())
        if (key != "views") warnings->push_back(path + ": " + key + ": unknown key ignored");
    std::vector<scene::Camera> cameras;
    LoadOptions options;
    options.limits = limits;
    for (size_t i = 0; i < list->size(); ++i) {
      nlohmann::json wrapper;
      wrapper["camera"] = (*list)[i];
      // OpenCV cameras carry their own image size; the scene's is irrelevant here.
      LoadStats stats;
      auto parsed = parse_scene_json(wrapper.dump(), path, ".", options, &stats);
      const std::string view = "views[" + std::to_string(i) + "]";
      if (!parsed) {
        std::string msg = parsed.error().message;
        if (msg.rfind("camera.", 0) == 0)
          return Error{path, 0, view + msg.substr(6)};  // .opencv.fx
        return Error{path, 0, view + ": " + msg};
      }
      if (warnings)
        for (std::string w : stats.warnings) {
          if (w.rfind("camera", 0) == 0) w.replace(0, 6, view);
          warnings->push_back(path + ": " + w);
        }
      cameras.push_back(parsed->camera);
    }
    return cameras;
  } catch (const std::exception& e) {  // allocation failure
    return Error{path, 0, std::string("cannot load views file: ") + e.what()};
  }
}

}  // namespace candela::io
