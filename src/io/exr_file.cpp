// Multi-layer EXR writing: named float channels in, an OpenEXR 2.0 scanline file out (tinyexr,
// a shared library; no TINYEXR_IMPLEMENTATION here). OpenEXR wants channels in alphabetical
// order in the header, so they are sorted by name; "layer.channel" names are how OpenEXR
// readers group layers. Encoded in memory, then written atomically (io/atomic_write.h).
#include "io/exr_file.h"

#include <tinyexr.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <set>

#include "core/fixed.h"
#include "io/atomic_write.h"

namespace candela::io {

Status write_exr(const std::string& path, int width, int height,
                 const std::vector<ExrChannel>& channels) {
  if (width <= 0 || height <= 0 || width > kMaxImageSize || height > kMaxImageSize)
    return Error{path, 0,
                 "cannot write a " + std::to_string(width) + "x" + std::to_string(height) + " EXR"};
  if (channels.empty()) return Error{path, 0, "an EXR needs at least one channel"};
  std::vector<const ExrChannel*> sorted;
  std::set<std::string> names;
  for (const ExrChannel& c : channels) {
    if (c.name.empty() || c.name.size() > 255)
      return Error{path, 0, "bad EXR channel name \"" + c.name + "\""};
    if (!names.insert(c.name).second)
      return Error{path, 0, "duplicate EXR channel \"" + c.name + "\""};
    if (c.values.size() != size_t(width) * size_t(height))
      return Error{path, 0,
                   "EXR channel \"" + c.name + "\" has " + std::to_string(c.values.size()) +
                       " values, width * height expected"};
    sorted.push_back(&c);
  }
  std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->name < b->name; });

  EXRHeader header;
  InitEXRHeader(&header);
  EXRImage image;
  InitEXRImage(&image);
  const int n = static_cast<int>(sorted.size());
  std::vector<EXRChannelInfo> info(sorted.size());
  std::vector<int> types(sorted.size(), TINYEXR_PIXELTYPE_FLOAT);
  std::vector<unsigned char*> planes(sorted.size());
  for (size_t i = 0; i < sorted.size(); ++i) {
    std::memset(&info[i], 0, sizeof(EXRChannelInfo));
    std::memcpy(info[i].name, sorted[i]->name.c_str(), sorted[i]->name.size());
    // tinyexr only reads through the pointers.
    planes[i] = reinterpret_cast<unsigned char*>(const_cast<float*>(sorted[i]->values.data()));
  }
  image.images = planes.data();
  image.width = width;
  image.height = height;
  image.num_channels = n;
  header.num_channels = n;
  header.channels = info.data();
  header.pixel_types = types.data();
  header.requested_pixel_types = types.data();
  header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;
  const char* err = nullptr;
  unsigned char* memory = nullptr;
  const size_t size = SaveEXRImageToMemory(&image, &header, &memory, &err);
  if (size == 0) {
    const std::string msg = err ? err : "unknown error";
    if (err) FreeEXRErrorMessage(err);
    free(memory);
    return Error{path, 0, "cannot encode EXR: " + msg};
  }
  const std::string bytes(reinterpret_cast<const char*>(memory), size);
  free(memory);  // tinyexr allocates with malloc
  return write_file_atomically(path, bytes, "EXR");
}

}  // namespace candela::io
