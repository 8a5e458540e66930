// AOV names and the Frame's 8-bit view (candela/frame.h). The display transform is color/'s
// (tone_map, then the sRGB transfer, then quantize8); with the defaults (clamp, 0 EV, no
// dither) it is core's exact srgb8_from_linear, the encoder every renderer's PNG used before.
#include <candela/frame.h>

#include <array>

#include "color/dither.h"
#include "color/tone_map.h"
#include "core/srgb.h"
#include "core/vec.h"
#include "render/errors.h"

namespace candela {
namespace {

struct AovEntry {
  Aov aov;
  const char* name;
  int channels;
  bool integer;
};
constexpr std::array<AovEntry, kAovCount> kAovs{{
    {Aov::Depth, "depth", 1, false},
    {Aov::Distance, "distance", 1, false},
    {Aov::Normal, "normal", 3, false},
    {Aov::NormalView, "normal_view", 3, false},
    {Aov::ObjectId, "object_id", 1, true},
    {Aov::TriangleId, "triangle_id", 1, true},
    {Aov::MaterialId, "material_id", 1, true},
    {Aov::Mask, "mask", 1, false},
    {Aov::Albedo, "albedo", 3, false},
    {Aov::Uv, "uv", 2, false},
    {Aov::Overdraw, "overdraw", 1, true},
}};

const AovEntry& entry(Aov a) {
  return kAovs[static_cast<size_t>(a)];
}

}  // namespace

const char* aov_name(Aov aov) {
  return entry(aov).name;
}
int aov_channels(Aov aov) {
  return entry(aov).channels;
}
bool aov_is_integer(Aov aov) {
  return entry(aov).integer;
}

std::optional<Aov> parse_aov(const std::string& name) {
  if (name == "id") return Aov::ObjectId;
  for (const AovEntry& e : kAovs)
    if (name == e.name) return e.aov;
  return std::nullopt;
}

const std::vector<float>* Frame::floats(Aov aov) const {
  switch (aov) {
    case Aov::Depth:
      return &depth;
    case Aov::Distance:
      return &distance;
    case Aov::Normal:
      return &normal;
    case Aov::NormalView:
      return &normal_view;
    case Aov::Mask:
      return &mask;
    case Aov::Albedo:
      return &albedo;
    case Aov::Uv:
      return &uv;
    default:
      return nullptr;
  }
}

const std::vector<uint32_t>* Frame::integers(Aov aov) const {
  switch (aov) {
    case Aov::ObjectId:
      return &object_id;
    case Aov::TriangleId:
      return &triangle_id;
    case Aov::MaterialId:
      return &material_id;
    case Aov::Overdraw:
      return &overdraw;
    default:
      return nullptr;
  }
}

bool Frame::has(Aov aov) const {
  const auto* f = floats(aov);
  return f ? !f->empty() : !integers(aov)->empty();
}

std::vector<uint8_t> to_srgb8(const std::vector<float>& rgb, int width, int height,
                              const ToneMapping& tone) {
  if (width < 0 || height < 0 || rgb.size() != size_t(width) * size_t(height) * 3)
    api::raise("to_srgb8: expected " + std::to_string(width) + "x" + std::to_string(height) +
               "x3 values, got " + std::to_string(rgb.size()));
  if (!std::isfinite(tone.exposure)) api::raise("to_srgb8: the exposure must be finite");
  std::vector<uint8_t> out(rgb.size());
  if (tone.curve == ToneCurve::Clamp && tone.exposure == 0 && tone.dither == Dither::None) {
    for (size_t i = 0; i < rgb.size(); ++i) out[i] = srgb8_from_linear(rgb[i]);
    return out;
  }
  const color::ToneCurve curve = tone.curve == ToneCurve::Reinhard ? color::ToneCurve::Reinhard
                                 : tone.curve == ToneCurve::Filmic ? color::ToneCurve::Filmic
                                                                   : color::ToneCurve::Clamp;
  std::vector<float> encoded(rgb.size());
  for (size_t i = 0; i < rgb.size(); i += 3) {
    const Color d = color::tone_map({rgb[i], rgb[i + 1], rgb[i + 2]}, curve, tone.exposure);
    encoded[i] = srgb_from_linear(d.x);
    encoded[i + 1] = srgb_from_linear(d.y);
    encoded[i + 2] = srgb_from_linear(d.z);
  }
  const color::Dither dither = tone.dither == Dither::Ordered ? color::Dither::Ordered
                               : tone.dither == Dither::FloydSteinberg
                                   ? color::Dither::FloydSteinberg
                                   : color::Dither::Round;
  return color::quantize8(encoded, width, height, 3, dither);
}

std::vector<uint8_t> to_srgb8(const Frame& frame) {
  return to_srgb8(frame.color, frame.width, frame.height, frame.tone);
}

}  // namespace candela
