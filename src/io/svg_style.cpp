// SVG paint and presentation properties (SVG 1.1 11, the subset of docs/svg.md): colour syntax
// (#rgb, #rrggbb, rgb() with numbers or percentages, hsl() as CSS Color 3 defines it (hue in
// degrees, saturation and lightness in percent, on the encoded sRGB values; color/color_space.h),
// a table of named colours) and the cascade:
// presentation attributes first, then the style attribute's declarations override them (CSS);
// opacity multiplies down the tree (group opacity approximated), the others inherit.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "color/color_space.h"
#include "io/svg_detail.h"

namespace candela::io::svg_detail {

int Context::line_of(const pugi::xml_node& n) const {
  const ptrdiff_t off = n.offset_debug();
  if (off < 0) return 0;
  return 1 + static_cast<int>(std::count(
                 text.begin(), text.begin() + std::min<ptrdiff_t>(off, text.size()), '\n'));
}

void Context::warn(const pugi::xml_node& n, const std::string& what) {
  if (stats.warnings.size() >= kMaxSvgWarnings) {
    ++stats.warnings_dropped;
    return;
  }
  stats.warnings.push_back(Error{name, line_of(n), what}.to_string());
}

std::optional<Rgba> parse_color(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  s.erase(0, s.find_first_not_of(" \t\r\n"));
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  auto rgb8 = [](unsigned v) {
    return Rgba{((v >> 16) & 255) / 255.0f, ((v >> 8) & 255) / 255.0f, (v & 255) / 255.0f, 1};
  };
  if (!s.empty() && s[0] == '#') {
    const std::string h = s.substr(1);
    if ((h.size() != 3 && h.size() != 6) ||
        h.find_first_not_of("0123456789abcdef") != std::string::npos)
      return std::nullopt;
    unsigned v = std::stoul(h, nullptr, 16);
    if (h.size() == 3) v = ((v >> 8) & 15) * 0x110000 + ((v >> 4) & 15) * 0x1100 + (v & 15) * 0x11;
    return rgb8(v);
  }
  if (s.rfind("rgb(", 0) == 0 && s.back() == ')') {
    Scanner sc{s.c_str() + 4, s.c_str() + s.size() - 1};
    float c[3];
    for (float& ci : c) {
      double v;
      if (!sc.number(v)) return std::nullopt;
      sc.skip_ws();
      if (sc.p < sc.end && *sc.p == '%') {
        ++sc.p;
        v = v * 255 / 100;
      }
      ci = static_cast<float>(std::clamp(v, 0.0, 255.0) / 255);
      sc.skip_sep();
    }
    if (!sc.done()) return std::nullopt;
    return Rgba{c[0], c[1], c[2], 1};
  }
  if (s.rfind("hsl(", 0) == 0 && s.back() == ')') {
    Scanner sc{s.c_str() + 4, s.c_str() + s.size() - 1};
    double h, sat, light;
    if (!sc.number(h)) return std::nullopt;
    sc.skip_sep();
    for (double* v : {&sat, &light}) {
      if (!sc.number(*v)) return std::nullopt;
      sc.skip_ws();
      if (!(sc.p < sc.end && *sc.p == '%')) return std::nullopt;  // CSS: percentages only
      ++sc.p;
      sc.skip_sep();
    }
    if (!sc.done() || !std::isfinite(h)) return std::nullopt;
    h = std::fmod(std::fmod(h, 360.0) + 360.0, 360.0);  // any angle, as CSS wraps it
    const Color c = color::rgb_from_hsl({static_cast<float>(h),
                                         static_cast<float>(std::clamp(sat, 0.0, 100.0) / 100),
                                         static_cast<float>(std::clamp(light, 0.0, 100.0) / 100)});
    return Rgba{c.x, c.y, c.z, 1};
  }
  static const std::map<std::string, unsigned> kNames = {
      {"black", 0x000000},      {"silver", 0xc0c0c0},      {"gray", 0x808080},
      {"grey", 0x808080},       {"white", 0xffffff},       {"maroon", 0x800000},
      {"red", 0xff0000},        {"purple", 0x800080},      {"fuchsia", 0xff00ff},
      {"magenta", 0xff00ff},    {"green", 0x008000},       {"lime", 0x00ff00},
      {"olive", 0x808000},      {"yellow", 0xffff00},      {"navy", 0x000080},
      {"blue", 0x0000ff},       {"teal", 0x008080},        {"aqua", 0x00ffff},
      {"cyan", 0x00ffff},       {"orange", 0xffa500},      {"gold", 0xffd700},
      {"pink", 0xffc0cb},       {"brown", 0xa52a2a},       {"coral", 0xff7f50},
      {"crimson", 0xdc143c},    {"indigo", 0x4b0082},      {"violet", 0xee82ee},
      {"khaki", 0xf0e68c},      {"salmon", 0xfa8072},      {"tomato", 0xff6347},
      {"orchid", 0xda70d6},     {"tan", 0xd2b48c},         {"skyblue", 0x87ceeb},
      {"steelblue", 0x4682b4},  {"darkblue", 0x00008b},    {"darkgreen", 0x006400},
      {"darkred", 0x8b0000},    {"darkgray", 0xa9a9a9},    {"darkgrey", 0xa9a9a9},
      {"lightgray", 0xd3d3d3},  {"lightgrey", 0xd3d3d3},   {"lightblue", 0xadd8e6},
      {"lightgreen", 0x90ee90}, {"beige", 0xf5f5dc},       {"turquoise", 0x40e0d0},
      {"chocolate", 0xd2691e},  {"forestgreen", 0x228b22}, {"royalblue", 0x4169e1},
      {"slategray", 0x708090},  {"darkorange", 0xff8c00},  {"seagreen", 0x2e8b57},
      {"ivory", 0xfffff0}};
  if (auto it = kNames.find(s); it != kNames.end()) return rgb8(it->second);
  return std::nullopt;
}

namespace {

std::optional<double> opacity_value(const char* v) {
  double x;
  Scanner sc = scan(v);
  if (!sc.number(x) || !sc.done() || !std::isfinite(x)) return std::nullopt;
  return std::clamp(x, 0.0, 1.0);
}

// Applies one presentation property; false when the value is not understood.
bool apply_property(Style& s, const std::string& key, const char* v) {
  const std::string val = v;
  auto paint = [&](std::optional<Rgba>& target) {
    if (val == "none") {
      target.reset();
      return true;
    }
    if (val == "currentColor") {
      target = Rgba{0, 0, 0, 1};
      return true;
    }
    auto c = parse_color(val);
    if (!c) return false;
    target = c;
    return true;
  };
  if (key == "fill") return paint(s.fill);
  if (key == "stroke") return paint(s.stroke);
  if (key == "stroke-width") {
    auto w = length(v);
    if (!w || !std::isfinite(*w) || *w < 0) return false;
    s.stroke_width = *w;
    return true;
  }
  if (key == "stroke-miterlimit") {
    double x;
    Scanner sc = scan(v);
    if (!sc.number(x) || !sc.done() || !(x >= 1) || !std::isfinite(x)) return false;
    s.miter_limit = x;
    return true;
  }
  if (key == "fill-rule") {
    if (val == "nonzero")
      s.fill_rule = scene::FillRule::NonZero;
    else if (val == "evenodd")
      s.fill_rule = scene::FillRule::EvenOdd;
    else
      return false;
    return true;
  }
  if (key == "stroke-linejoin") {
    if (val == "miter" || val == "miter-clip" || val == "arcs")
      s.join = scene::LineJoin::Miter;
    else if (val == "bevel")
      s.join = scene::LineJoin::Bevel;
    else if (val == "round")
      s.join = scene::LineJoin::Round;
    else
      return false;
    return true;
  }
  if (key == "stroke-linecap") {
    if (val == "butt")
      s.cap = scene::LineCap::Butt;
    else if (val == "square")
      s.cap = scene::LineCap::Square;
    else if (val == "round")
      s.cap = scene::LineCap::Round;
    else
      return false;
    return true;
  }
  double* target = key == "opacity"          ? &s.opacity
                   : key == "fill-opacity"   ? &s.fill_opacity
                   : key == "stroke-opacity" ? &s.stroke_opacity
                                             : nullptr;
  if (!target) return true;  // not a property of the subset: ignored
  auto o = opacity_value(v);
  if (!o) return false;
  *target = key == "opacity" ? *target * *o : *o;
  return true;
}

}  // namespace

void apply_style(Context& cx, const pugi::xml_node& n, Style& s) {
  static constexpr const char* kProps[] = {
      "fill",         "stroke",          "stroke-width",   "stroke-miterlimit",
      "fill-rule",    "stroke-linejoin", "stroke-linecap", "opacity",
      "fill-opacity", "stroke-opacity"};
  for (const char* key : kProps)
    if (auto a = n.attribute(key))
      if (!apply_property(s, key, a.value()))
        cx.warn(n, std::string("bad value for ") + key + ": '" + a.value() + "'");
  if (auto a = n.attribute("style")) {  // "key: value; ..." overrides the attributes (CSS)
    std::stringstream ss(a.value());
    std::string decl;
    while (std::getline(ss, decl, ';')) {
      const size_t colon = decl.find(':');
      if (colon == std::string::npos) continue;
      auto trim = [](std::string t) {
        t.erase(0, t.find_first_not_of(" \t\r\n"));
        t.erase(t.find_last_not_of(" \t\r\n") + 1);
        return t;
      };
      const std::string key = trim(decl.substr(0, colon)), val = trim(decl.substr(colon + 1));
      if (!apply_property(s, key, val.c_str()))
        cx.warn(n, "bad value for " + key + ": '" + val + "'");
    }
  }
}

}  // namespace candela::io::svg_detail
