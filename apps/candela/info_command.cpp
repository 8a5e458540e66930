// The info subcommand (see info_command.h): one section per kind of content, on
// stdout.
#include "info_command.h"

#include <candela/candela.h>

#include <cstdio>
#include <string>

namespace candela::app {

CLI::App* add_info_command(CLI::App& app, InfoCommand& c) {
  auto* cmd = app.add_subcommand("info",
                                 "describe a scene or model (JSON, glTF, OBJ): meshes, materials, "
                                 "textures, cameras, lights, bounds");
  cmd->add_option("file", c.path, "scene file or model")->required();
  cmd->add_option("--camera", c.camera, "glTF: the camera to describe, by name or index");
  cmd->add_flag("--allow-outside-paths", c.allow_outside_paths,
                "glTF: allow buffer/image URIs outside the file's folder");
  return cmd;
}

namespace {

const char* projection_name(Projection p) {
  return p == Projection::OpenCv         ? "opencv"
         : p == Projection::Orthographic ? "orthographic"
                                         : "perspective";
}

std::string fov_text(float fov) {
  char buf[48];
  std::snprintf(buf, sizeof buf, ", fov_y %g", fov);
  return buf;
}

}  // namespace

int run_info(const InfoCommand& c) {
  try {
    LoadOptions lo;
    lo.camera = c.camera;
    lo.allow_outside_paths = c.allow_outside_paths;
    const SceneInfo i = Scene::load(c.path, lo).info();
    std::printf("file:       %s\n", c.path.c_str());
    std::printf("meshes:     %zu (%zu triangles, %zu vertices", i.meshes, i.triangles, i.vertices);
    std::printf(i.faces_dropped ? ", %zu faces dropped)\n" : ")\n", i.faces_dropped);
    std::printf("objects:    %zu\n", i.objects.size());
    for (const ObjectInfo& o : i.objects)
      std::printf("  %4u  %-28s mesh %u, material %u (%s)\n", o.id, o.name.c_str(), o.mesh,
                  o.material,
                  o.material <= i.materials.size() ? i.materials[o.material - 1].c_str() : "?");
    std::printf("materials:  %zu (%zu emissive)\n", i.materials.size(), i.emissive_materials);
    for (size_t m = 0; m < i.materials.size(); ++m)
      std::printf("  %4zu  %s\n", m + 1, i.materials[m].c_str());
    std::printf("textures:   %zu\n", i.textures.size());
    for (const TextureInfo& t : i.textures)
      std::printf("        %s (%dx%d)\n", t.name.c_str(), t.width, t.height);
    std::printf("lights:     %zu directional, %zu point, %zu spot; environment: %s\n",
                i.directional_lights, i.point_lights, i.spot_lights, i.environment ? "yes" : "no");
    const Camera& cam = i.camera;
    std::printf("camera:     %s, near %g, far %g", projection_name(cam.projection), cam.near,
                cam.far);
    if (cam.projection == Projection::OpenCv)
      std::printf(", fx %g fy %g cx %g cy %g skew %g for %dx%d\n", cam.K[0], cam.K[4], cam.K[2],
                  cam.K[5], cam.K[1], cam.width, cam.height);
    else
      std::printf(", eye (%g, %g, %g), target (%g, %g, %g)%s\n", cam.eye[0], cam.eye[1], cam.eye[2],
                  cam.target[0], cam.target[1], cam.target[2],
                  cam.projection == Projection::Perspective ? fov_text(cam.fov_y_deg).c_str() : "");
    std::printf("image:      %dx%d\n", i.width, i.height);
    if (i.bounds_empty)
      std::printf("bounds:     empty\n");
    else
      std::printf("bounds:     (%g, %g, %g) to (%g, %g, %g)\n", i.bounds_min[0], i.bounds_min[1],
                  i.bounds_min[2], i.bounds_max[0], i.bounds_max[1], i.bounds_max[2]);
    for (const std::string& w : i.warnings) std::printf("warning:    %s\n", w.c_str());
  } catch (const Exception& e) {
    std::fprintf(stderr, "candela: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace candela::app
