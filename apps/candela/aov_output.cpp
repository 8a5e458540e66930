// AOV files. Rows are flipped to top-first, as image files store them.
#include "aov_output.h"

#include <algorithm>

#include "io/exr_file.h"

namespace candela::app {
namespace {

struct AovName {
  const char* name;
  uint32_t bit;
};
constexpr AovName kAovNames[] = {{"depth", raster::kAovDepth},
                                 {"distance", raster::kAovDistance},
                                 {"normal", raster::kAovNormalWorld},
                                 {"normal_view", raster::kAovNormalView},
                                 {"id", raster::kAovObjectId},
                                 {"material_id", raster::kAovMaterialId},
                                 {"mask", raster::kAovMask},
                                 {"albedo", raster::kAovAlbedo},
                                 {"uv", raster::kAovUv}};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A float plane, or several interleaved (H, W, C), rows top first.
std::vector<float> interleave(const raster::Framebuffer& fb,
                              std::initializer_list<const std::vector<float>*> planes) {
  std::vector<std::vector<float>> rows;
  for (const auto* p : planes) rows.push_back(raster::rows_top_first(fb, *p));
  std::vector<float> out(rows[0].size() * rows.size());
  for (size_t i = 0; i < rows[0].size(); ++i)
    for (size_t c = 0; c < rows.size(); ++c) out[i * rows.size() + c] = rows[c][i];
  return out;
}

std::vector<uint16_t> to_u16(const std::vector<uint32_t>& v) {
  std::vector<uint16_t> out(v.size());
  std::transform(v.begin(), v.end(), out.begin(),
                 [](uint32_t x) { return static_cast<uint16_t>(std::min<uint32_t>(x, 65535)); });
  return out;
}

}  // namespace

Result<uint32_t> parse_aov_list(const std::vector<std::string>& names) {
  uint32_t bits = 0;
  for (const std::string& n : names) {
    if (n == "all") {
      for (const AovName& a : kAovNames) bits |= a.bit;
      continue;
    }
    const auto* it = std::find_if(std::begin(kAovNames), std::end(kAovNames),
                                  [&](const AovName& a) { return n == a.name; });
    if (it == std::end(kAovNames))
      return Error{
          "", 0,
          "unknown AOV '" + n +
              "' (depth, distance, normal, normal_view, id, material_id, mask, albedo, uv, all)"};
    bits |= it->bit;
  }
  return bits;
}

Status write_aovs(const raster::Framebuffer& fb, const std::string& path) {
  const raster::AovBuffers& a = fb.aov;
  const auto u32_rows = [&](const std::vector<uint32_t>& v) {
    return raster::rows_top_first(fb, v);
  };
  if (ends_with(path, ".exr")) {
    std::vector<io::ExrChannel> ch;
    const auto add = [&](const std::string& name, const std::vector<float>& plane) {
      if (!plane.empty()) ch.push_back({name, raster::rows_top_first(fb, plane)});
    };
    add("R", fb.r), add("G", fb.g), add("B", fb.b);
    add("depth.Z", a.depth), add("distance.Z", a.distance), add("mask.A", a.mask);
    const char* xyz[] = {"X", "Y", "Z"};
    const char* rgb[] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
      add(std::string("normal.") + xyz[c], a.normal_world[c]);
      add(std::string("normal_view.") + xyz[c], a.normal_view[c]);
      add(std::string("albedo.") + rgb[c], a.albedo[c]);
    }
    add("uv.U", a.uv[0]), add("uv.V", a.uv[1]);
    // Ids as floats are exact up to 2^24.
    const auto add_ids = [&](const std::string& name, const std::vector<uint32_t>& ids) {
      if (ids.empty()) return;
      const std::vector<uint32_t> rows = u32_rows(ids);
      ch.push_back({name, std::vector<float>(rows.begin(), rows.end())});
    };
    add_ids("object_id.id", a.object_id), add_ids("material_id.id", a.material_id);
    return io::write_exr(path, fb.width, fb.height, ch);
  }
  const size_t h = size_t(fb.height), w = size_t(fb.width);
  const auto npy = [&](const std::string& name, const std::vector<float>& values,
                       size_t channels) -> Status {
    std::vector<size_t> shape{h, w};
    if (channels > 1) shape.push_back(channels);
    return io::write_npy(path + "_" + name + ".npy", values, shape);
  };
  if (!a.depth.empty())
    if (auto r = npy("depth", interleave(fb, {&a.depth}), 1); !r) return r;
  if (!a.distance.empty())
    if (auto r = npy("distance", interleave(fb, {&a.distance}), 1); !r) return r;
  if (!a.normal_world[0].empty())
    if (auto r =
            npy("normal",
                interleave(fb, {&a.normal_world[0], &a.normal_world[1], &a.normal_world[2]}), 3);
        !r)
      return r;
  if (!a.normal_view[0].empty())
    if (auto r = npy("normal_view",
                     interleave(fb, {&a.normal_view[0], &a.normal_view[1], &a.normal_view[2]}), 3);
        !r)
      return r;
  if (!a.albedo[0].empty())
    if (auto r = npy("albedo", interleave(fb, {&a.albedo[0], &a.albedo[1], &a.albedo[2]}), 3); !r)
      return r;
  if (!a.uv[0].empty())
    if (auto r = npy("uv", interleave(fb, {&a.uv[0], &a.uv[1]}), 2); !r) return r;
  const auto ids = [&](const std::string& name, const std::vector<uint32_t>& v) -> Status {
    if (v.empty()) return {};
    const std::vector<uint32_t> rows = u32_rows(v);
    if (auto r = io::write_npy(path + "_" + name + ".npy", rows, {h, w}); !r) return r;
    return io::write_png16(path + "_" + name + ".png", fb.width, fb.height, to_u16(rows));
  };
  if (auto r = ids("id", a.object_id); !r) return r;
  if (auto r = ids("material_id", a.material_id); !r) return r;
  if (!a.mask.empty()) {
    const std::vector<float> rows = raster::rows_top_first(fb, a.mask);
    std::vector<uint16_t> m(rows.size());
    std::transform(rows.begin(), rows.end(), m.begin(), [](float v) {
      return static_cast<uint16_t>(std::clamp(v, 0.0f, 1.0f) * 65535.0f + 0.5f);
    });
    if (auto r = io::write_png16(path + "_mask.png", fb.width, fb.height, m); !r) return r;
    if (auto r = npy("mask", rows, 1); !r) return r;
  }
  return {};
}

}  // namespace candela::app
