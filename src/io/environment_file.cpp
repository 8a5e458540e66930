// Environment-map files (see environment_file.h): checked reading (io/file_access), then the
// decoder the content names.
#include "io/environment_file.h"

#include <stb_image_write.h>

#include "io/atomic_write.h"
#include "io/exr_decode.h"
#include "io/file_access.h"
#include "io/radiance_hdr.h"

namespace candela::io {
namespace {

Result<scene::EnvironmentMap> load(const std::string& path, Budget& budget) {
  auto bytes = read_file(path, "environment map", budget);
  if (!bytes) return bytes.error();
  Result<HdrImage> img = is_openexr(*bytes) ? decode_openexr(*bytes, path, budget)
                         : is_radiance_hdr(*bytes)
                             ? decode_radiance_hdr(*bytes, path, budget)
                             : Result<HdrImage>(Error{path, 0,
                                                      "cannot decode environment map: neither "
                                                      "a Radiance .hdr nor an OpenEXR file"});
  if (!img) return img.error();
  scene::EnvironmentMap m;
  m.name = path;
  m.width = img->width, m.height = img->height;
  m.texels = std::move(img->texels);
  return m;
}

void append(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
}

}  // namespace

Result<scene::EnvironmentMap> load_environment_map(const std::string& path, Budget* budget) {
  Budget local;
  try {
    return load(path, budget ? *budget : local);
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
  std::string bytes;
  if (!stbi_write_hdr_to_func(&append, &bytes, width, height, 3, rgb.data()))
    return Error{path, 0, "cannot encode .hdr"};
  return write_file_atomically(path, bytes, ".hdr");
}

}  // namespace candela::io
