// Output files of the render subcommand (see render_output.h).
#include "render_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace candela::app {

bool has_extension(const std::string& path, const std::string& ext) {
  if (path.size() < ext.size()) return false;
  std::string tail = path.substr(path.size() - ext.size());
  std::transform(tail.begin(), tail.end(), tail.begin(),
                 [](unsigned char ch) { return std::tolower(ch); });
  return tail == ext;
}

bool output_extension_ok(const std::string& path) {
  for (const char* e : {".png", ".jpg", ".jpeg", ".exr", ".npy"})
    if (has_extension(path, e)) return true;
  return false;
}

std::string strip_extension(const std::string& path) {
  const size_t dot = path.rfind('.'), slash = path.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path;
  return path.substr(0, dot);
}

std::string view_path(const std::string& path, size_t index, size_t count) {
  if (count <= 1 || path.empty()) return path;
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "_%03zu", index);
  const std::string stem = strip_extension(path);
  return stem + suffix + path.substr(stem.size());
}

namespace {

// The depth AOV as grey: covered pixels 1 (farthest) .. 255 (nearest),
// background 0.
void write_depth_preview(const Frame& frame, const std::string& path) {
  if (has_extension(path, ".npy") || has_extension(path, ".exr")) {
    ImageData im;
    im.width = frame.width, im.height = frame.height, im.channels = 1;
    im.f32 = frame.depth;
    write_image(path, im);
    std::fprintf(stderr, "depth: view depth (+inf where no surface) in %s\n", path.c_str());
    return;
  }
  float lo = INFINITY, hi = -INFINITY;
  for (float d : frame.depth)
    if (std::isfinite(d)) lo = std::min(lo, d), hi = std::max(hi, d);
  std::vector<uint8_t> grey(frame.depth.size(), 0);
  const float span = hi > lo ? hi - lo : 1.0f;
  for (size_t i = 0; i < grey.size(); ++i) {
    const float d = frame.depth[i];
    if (!std::isfinite(d)) continue;
    const float t = 1.0f - (d - lo) / span;  // nearest white
    grey[i] = static_cast<uint8_t>(std::lround(std::clamp(1.0f + t * 254.0f, 1.0f, 255.0f)));
  }
  ImageData im;
  im.width = frame.width, im.height = frame.height, im.channels = 1;
  im.u8 = grey;
  write_image(path, im);
  if (lo <= hi)
    std::fprintf(stderr, "depth: view depth %.6g (white) to %.6g (darkest) in %s\n", lo, hi,
                 path.c_str());
  else
    std::fprintf(stderr, "depth: nothing drawn, %s is black\n", path.c_str());
}

}  // namespace

void write_outputs(Frame& frame, const RenderCommand& c, const std::vector<Aov>& aovs, size_t view,
                   size_t views) {
  write_color(frame, view_path(c.output, view, views));
  if (!c.hdr_path.empty()) write_color(frame, view_path(c.hdr_path, view, views));
  if (!c.depth_path.empty()) {
    write_depth_preview(frame, view_path(c.depth_path, view, views));
    if (std::find(aovs.begin(), aovs.end(), Aov::Depth) == aovs.end()) frame.depth.clear();
  }
  if (!aovs.empty()) write_aovs(frame, view_path(c.aov_output, view, views));
}

}  // namespace candela::app
