// `candela info FILE`: what a scene file or model holds (meshes, triangles,
// objects, materials, textures, lights, the camera, the world bounds), from
// candela::Scene::info. Exit 1 for a file that does not load (the message names
// it).
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace candela::app {

struct InfoCommand {
  std::string path;
  std::string camera;  // glTF: the camera by name or index
  bool allow_outside_paths = false;
};

CLI::App* add_info_command(CLI::App& app, InfoCommand& c);
int run_info(const InfoCommand& c);

}  // namespace candela::app
