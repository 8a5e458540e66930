// Writing frames, AOVs and images (candela/image_io.h) through io/ (PNG and JPEG by stb, EXR by
// tinyexr, .npy and 16-bit PNG by io's own writers). The Frame's arrays are already top row
// first, as every one of these formats stores them.
#include <candela/image_io.h>

#include <algorithm>

#include "core/srgb.h"
#include "io/exr_file.h"
#include "io/image_file.h"
#include "render/errors.h"

namespace candela {
namespace {

using api::raise;
using api::take;

std::string extension_of(const std::string& path) {
  const size_t dot = path.rfind('.'), slash = path.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

void write_8bit(const std::string& path, const std::string& ext, Image8 image) {
  if (ext == ".png")
    take(io::write_png(path, image));
  else if (ext == ".jpg" || ext == ".jpeg")
    take(io::write_jpeg(path, image));
  else
    raise(Error{path, 0, "cannot write \"" + ext + "\" files (" + color_extensions() + ")"});
}

// One channel of an interleaved array.
template <class T>
std::vector<T> channel(const std::vector<T>& v, int channels, int c) {
  std::vector<T> out(v.size() / size_t(channels));
  for (size_t i = 0; i < out.size(); ++i) out[i] = v[i * size_t(channels) + size_t(c)];
  return out;
}

std::vector<uint16_t> to_u16(const std::vector<uint32_t>& v) {
  std::vector<uint16_t> out(v.size());
  std::transform(v.begin(), v.end(), out.begin(),
                 [](uint32_t x) { return static_cast<uint16_t>(std::min<uint32_t>(x, 65535)); });
  return out;
}

}  // namespace

const char* color_extensions() {
  return ".png, .jpg, .jpeg, .exr, .npy";
}

void write_image(const std::string& path, const ImageData& im) {
  const std::string ext = extension_of(path);
  const size_t n = size_t(std::max(im.width, 0)) * size_t(std::max(im.height, 0)) *
                   size_t(std::max(im.channels, 0));
  if (im.width < 1 || im.height < 1 || im.channels < 1 || im.channels > 4)
    raise(Error{path, 0,
                "cannot write a " + std::to_string(im.width) + "x" + std::to_string(im.height) +
                    "x" + std::to_string(im.channels) + " image"});
  if ((im.u8.empty() ? im.f32.size() : im.u8.size()) != n || im.u8.empty() == im.f32.empty())
    raise(Error{path, 0, "the pixels do not match width x height x channels"});
  if (!im.f32.empty() && (ext == ".exr" || ext == ".npy")) {
    const std::vector<float> v(im.f32.begin(), im.f32.end());
    if (ext == ".npy") {
      std::vector<size_t> shape{size_t(im.height), size_t(im.width)};
      if (im.channels > 1) shape.push_back(size_t(im.channels));
      take(io::write_npy(path, v, shape));
      return;
    }
    static const char* kNames[4][4] = {{"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
    std::vector<io::ExrChannel> ch;
    for (int c = 0; c < im.channels; ++c)
      ch.push_back({kNames[im.channels - 1][c], channel(v, im.channels, c)});
    take(io::write_exr(path, im.width, im.height, ch));
    return;
  }
  if (ext == ".exr" || ext == ".npy")
    raise(Error{path, 0, "8-bit images are written as .png or .jpg"});
  Image8 out{im.width, im.height, im.channels, {}};
  if (!im.u8.empty()) {
    out.pixels.assign(im.u8.begin(), im.u8.end());
  } else {
    out.pixels.resize(n);
    for (size_t i = 0; i < n; ++i) out.pixels[i] = srgb8_from_linear(im.f32[i]);
  }
  if (im.channels == 2) raise(Error{path, 0, "grey + alpha images are not written"});
  write_8bit(path, ext, std::move(out));
}

void write_color(const Frame& frame, const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext == ".exr" || ext == ".npy") {
    ImageData im;
    im.width = frame.width, im.height = frame.height, im.channels = 3;
    im.f32 = frame.color;
    write_image(path, im);
    return;
  }
  if (ext != ".png" && ext != ".jpg" && ext != ".jpeg")
    raise(Error{path, 0,
                "cannot write \"" + ext + "\" pictures (" + color_extensions() +
                    "); name the output with one of those"});
  write_8bit(path, ext, Image8{frame.width, frame.height, 3, to_srgb8(frame)});
}

std::vector<std::string> write_aovs(const Frame& frame, const std::string& path) {
  std::vector<std::string> written;
  if (extension_of(path) == ".exr") {
    std::vector<io::ExrChannel> ch;
    const auto add = [&](const std::string& layer, const std::vector<float>& v, int channels,
                         std::initializer_list<const char*> names) {
      if (v.empty()) return;
      int c = 0;
      for (const char* n : names)
        ch.push_back({layer.empty() ? n : layer + "." + n, channel(v, channels, c++)});
    };
    add("", frame.color, 3, {"R", "G", "B"});
    add("depth", frame.depth, 1, {"Z"});
    add("distance", frame.distance, 1, {"Z"});
    add("mask", frame.mask, 1, {"A"});
    add("normal", frame.normal, 3, {"X", "Y", "Z"});
    add("normal_view", frame.normal_view, 3, {"X", "Y", "Z"});
    add("albedo", frame.albedo, 3, {"R", "G", "B"});
    add("uv", frame.uv, 2, {"U", "V"});
    // Ids as floats are exact up to 2^24.
    const auto add_ids = [&](const std::string& name, const std::vector<uint32_t>& ids) {
      if (!ids.empty()) ch.push_back({name, std::vector<float>(ids.begin(), ids.end())});
    };
    add_ids("object_id.id", frame.object_id);
    add_ids("triangle_id.id", frame.triangle_id);
    add_ids("material_id.id", frame.material_id);
    add_ids("overdraw.N", frame.overdraw);
    take(io::write_exr(path, frame.width, frame.height, ch));
    written.push_back(path);
    return written;
  }
  const size_t h = size_t(frame.height), w = size_t(frame.width);
  for (int a = 0; a < kAovCount; ++a) {
    const Aov aov = static_cast<Aov>(a);
    if (!frame.has(aov)) continue;
    std::vector<size_t> shape{h, w};
    if (aov_channels(aov) > 1) shape.push_back(size_t(aov_channels(aov)));
    const std::string base = path + "_" + aov_name(aov);
    if (aov_is_integer(aov)) {
      const std::vector<uint32_t>& v = *frame.integers(aov);
      take(io::write_npy(base + ".npy", v, shape));
      written.push_back(base + ".npy");
      if (aov != Aov::Overdraw) {
        take(io::write_png16(base + ".png", frame.width, frame.height, to_u16(v)));
        written.push_back(base + ".png");
      }
    } else {
      take(io::write_npy(base + ".npy", *frame.floats(aov), shape));
      written.push_back(base + ".npy");
    }
  }
  if (frame.has(Aov::Mask)) {
    std::vector<uint16_t> m(frame.mask.size());
    std::transform(frame.mask.begin(), frame.mask.end(), m.begin(), [](float v) {
      return static_cast<uint16_t>(std::clamp(v, 0.0f, 1.0f) * 65535.0f + 0.5f);
    });
    take(io::write_png16(path + "_mask.png", frame.width, frame.height, m));
    written.push_back(path + "_mask.png");
  }
  return written;
}

}  // namespace candela
