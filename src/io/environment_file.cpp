// Environment-map decoding (see environment_file.h). The format is chosen by the file's content
// (stb_image recognises the "#?RADIANCE" / "#?RGBE" signature, tinyexr the EXR magic number), so a
// misnamed file still loads and an unknown one is refused by name.
#include "io/environment_file.h"

#include <stb_image.h>
#include <stb_image_write.h>
#include <tinyexr.h>

#include <cstdlib>
#include <filesystem>

namespace candela::io {
namespace {

Status check_size(const std::string& path, int w, int h) {
  if (w < 1 || h < 1 || w > kMaxEnvironmentWidth || h > kMaxEnvironmentHeight)
    return Error{path, 0,
                 "environment map is " + std::to_string(w) + "x" + std::to_string(h) +
                     " (at most " + std::to_string(kMaxEnvironmentWidth) + "x" +
                     std::to_string(kMaxEnvironmentHeight) + ")"};
  return {};
}

Result<scene::EnvironmentMap> load_hdr(const std::string& path) {
  if (!stbi_is_hdr(path.c_str()))
    return Error{path, 0,
                 "cannot decode environment map: neither a Radiance .hdr nor an OpenEXR file"};
  int w = 0, h = 0, n = 0;
  if (!stbi_info(path.c_str(), &w, &h, &n))
    return Error{path, 0, std::string("cannot decode environment map: ") + stbi_failure_reason()};
  if (auto ok = check_size(path, w, h); !ok) return ok.error();
  float* px = stbi_loadf(path.c_str(), &w, &h, &n, 3);
  if (!px)
    return Error{path, 0, std::string("cannot decode environment map: ") + stbi_failure_reason()};
  scene::EnvironmentMap m;
  m.width = w, m.height = h;
  m.texels.resize(size_t(w) * size_t(h));
  for (size_t i = 0; i < m.texels.size(); ++i)
    m.texels[i] = {px[3 * i], px[3 * i + 1], px[3 * i + 2]};
  stbi_image_free(px);
  return m;
}

Result<scene::EnvironmentMap> load_exr(const std::string& path) {
  EXRVersion version;
  if (ParseEXRVersionFromFile(&version, path.c_str()) != TINYEXR_SUCCESS)
    return Error{path, 0, "cannot decode environment map: not an OpenEXR file"};
  EXRHeader header;
  InitEXRHeader(&header);
  const char* err = nullptr;
  if (ParseEXRHeaderFromFile(&header, &version, path.c_str(), &err) != TINYEXR_SUCCESS) {
    const std::string msg = err ? err : "bad header";
    if (err) FreeEXRErrorMessage(err);
    return Error{path, 0, "cannot decode environment map: " + msg};
  }
  const int w = header.data_window.max_x - header.data_window.min_x + 1;
  const int h = header.data_window.max_y - header.data_window.min_y + 1;
  FreeEXRHeader(&header);
  if (auto ok = check_size(path, w, h); !ok) return ok.error();
  float* rgba = nullptr;
  int rw = 0, rh = 0;
  if (LoadEXR(&rgba, &rw, &rh, path.c_str(), &err) != TINYEXR_SUCCESS) {
    const std::string msg = err ? err : "unknown error";
    if (err) FreeEXRErrorMessage(err);
    return Error{path, 0, "cannot decode environment map: " + msg};
  }
  scene::EnvironmentMap m;
  m.width = rw, m.height = rh;
  m.texels.resize(size_t(rw) * size_t(rh));
  for (size_t i = 0; i < m.texels.size(); ++i)
    m.texels[i] = {rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]};
  free(rgba);  // tinyexr allocates with malloc
  return m;
}

}  // namespace

Result<scene::EnvironmentMap> load_environment_map(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Error{path, 0, "cannot open environment map (missing or not a file)"};
  try {
    auto m = IsEXR(path.c_str()) == TINYEXR_SUCCESS ? load_exr(path) : load_hdr(path);
    if (m) m->name = path;
    return m;
  } catch (const std::exception& e) {  // allocation failure
    return Error{path, 0, std::string("cannot load environment map: ") + e.what()};
  }
}

Status write_hdr(const std::string& path, int width, int height, const std::vector<Color>& texels) {
  if (width < 1 || height < 1 || texels.size() != size_t(width) * size_t(height))
    return Error{
        path, 0,
        "cannot write a " + std::to_string(width) + "x" + std::to_string(height) + " .hdr"};
  std::vector<float> rgb(texels.size() * 3);
  for (size_t i = 0; i < texels.size(); ++i)
    rgb[3 * i] = texels[i].x, rgb[3 * i + 1] = texels[i].y, rgb[3 * i + 2] = texels[i].z;
  if (!stbi_write_hdr(path.c_str(), width, height, 3, rgb.data()))
    return Error{path, 0, "cannot write .hdr"};
  return {};
}

}  // namespace candela::io
