// SVG subset parser (see svg.h, docs/svg.md): pugixml builds the tree; an explicit stack walks
// it in document order carrying the current transform and the inherited style; shapes become
// scene::Contour lists in user space, mapped by the current transform (SVG 1.1 7.4), with
// quadratics degree-elevated to cubics and arcs converted by the endpoint-to-centre formulas of
// SVG 1.1 F.6.5 into cubics of at most 90 degrees (error ~3e-4 of the radius).
#include "io/svg.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <pugixml.hpp>
#include <set>
#include <sstream>

namespace candela::io {
namespace {

using scene::Affine2;
using scene::Contour;
using scene::PathSegment;
using scene::Rgba;
using scene::Vec2d;
constexpr double kPi = 3.14159265358979323846;
constexpr double kKappa = 0.5522847498307936;  // 4/3 (sqrt(2) - 1): quarter circle as a cubic

// --- Numbers and lists -------------------------------------------------------------------
struct Scanner {
  const char* p;
  const char* end;
  void skip_ws() {
    while (p < end && std::strchr(" \t\r\n", *p) && *p) ++p;
  }
  void skip_sep() {  // whitespace with at most one comma
    skip_ws();
    if (p < end && *p == ',') {
      ++p;
      skip_ws();
    }
  }
  bool done() {
    skip_ws();
    return p >= end;
  }
  // SVG number grammar: [+-] (digits [. digits] | . digits) [(e|E) [+-] digits]. No inf/nan/hex.
  bool number(double& out) {
    skip_ws();
    const char* s = p;
    const char* q = p;
    if (q < end && (*q == '+' || *q == '-')) ++q;
    const char* digits = q;
    while (q < end && std::isdigit(static_cast<unsigned char>(*q))) ++q;
    bool any = q > digits;
    if (q < end && *q == '.') {
      const char* f = ++q;
      while (q < end && std::isdigit(static_cast<unsigned char>(*q))) ++q;
      any = any || q > f;
    }
    if (!any) return false;
    if (q < end && (*q == 'e' || *q == 'E')) {
      const char* e = q + 1;
      if (e < end && (*e == '+' || *e == '-')) ++e;
      const char* ed = e;
      while (e < end && std::isdigit(static_cast<unsigned char>(*e))) ++e;
      if (e > ed) q = e;
    }
    const char* parse_from = (*s == '+') ? s + 1 : s;
    const auto r = std::from_chars(parse_from, q, out);
    if (r.ec == std::errc::result_out_of_range)
      out = (*s == '-') ? -HUGE_VAL : HUGE_VAL;
    else if (r.ec != std::errc())
      return false;
    p = q;
    return true;
  }
  bool flag(bool& out) {  // arc flags: a single 0 or 1, no separator needed after it
    skip_ws();
    if (p < end && (*p == '0' || *p == '1')) {
      out = *p++ == '1';
      return true;
    }
    return false;
  }
  bool starts_number() {
    skip_ws();
    return p < end &&
           (std::isdigit(static_cast<unsigned char>(*p)) || *p == '-' || *p == '+' || *p == '.');
  }
};

Scanner scan(const char* s) {
  return {s, s + std::strlen(s)};
}

std::optional<std::vector<double>> number_list(const char* s) {
  Scanner sc = scan(s);
  std::vector<double> v;
  double x;
  while (!sc.done()) {
    if (!sc.number(x)) return std::nullopt;
    v.push_back(x);
    sc.skip_sep();
  }
  return v;
}

// A length in user units: a number with an optional absolute unit (CSS 96 dpi).
std::optional<double> length(const char* s) {
  Scanner sc = scan(s);
  double v;
  if (!sc.number(v)) return std::nullopt;
  const std::string unit(sc.p, sc.end);
  const std::pair<const char*, double> units[] = {{"", 1},    {"px", 1},         {"pt", 96.0 / 72},
                                                  {"pc", 16}, {"mm", 96 / 25.4}, {"cm", 96 / 2.54},
                                                  {"in", 96}};
  std::string u = unit;
  while (!u.empty() && std::isspace(static_cast<unsigned char>(u.back()))) u.pop_back();
  for (const auto& [name, k] : units)
    if (u == name) return v * k;
  return std::nullopt;
}

// --- Transforms ----------------------------------------------------------------------------
std::optional<Affine2> parse_transform(const char* s) {
  Scanner sc = scan(s);
  Affine2 m;
  while (!sc.done()) {
    const char* name = sc.p;
    while (sc.p < sc.end && std::isalpha(static_cast<unsigned char>(*sc.p))) ++sc.p;
    const std::string fn(name, sc.p);
    sc.skip_ws();
    if (fn.empty() || sc.p >= sc.end || *sc.p != '(') return std::nullopt;
    ++sc.p;
    std::vector<double> a;
    double x;
    while (sc.number(x)) {
      a.push_back(x);
      sc.skip_sep();
    }
    sc.skip_ws();
    if (sc.p >= sc.end || *sc.p != ')') return std::nullopt;
    ++sc.p;
    sc.skip_sep();
    Affine2 t;
    const size_t n = a.size();
    if (fn == "matrix" && n == 6)
      t = {a[0], a[1], a[2], a[3], a[4], a[5]};
    else if (fn == "translate" && (n == 1 || n == 2))
      t = {1, 0, 0, 1, a[0], n == 2 ? a[1] : 0};
    else if (fn == "scale" && (n == 1 || n == 2))
      t = {a[0], 0, 0, n == 2 ? a[1] : a[0], 0, 0};
    else if (fn == "rotate" && (n == 1 || n == 3)) {
      const double r = a[0] * kPi / 180, c = std::cos(r), sn = std::sin(r);
      t = {c, sn, -sn, c, 0, 0};
      if (n == 3) t = Affine2{1, 0, 0, 1, a[1], a[2]} * t * Affine2{1, 0, 0, 1, -a[1], -a[2]};
    } else if (fn == "skewX" && n == 1)
      t = {1, 0, std::tan(a[0] * kPi / 180), 1, 0, 0};
    else if (fn == "skewY" && n == 1)
      t = {1, std::tan(a[0] * kPi / 180), 0, 1, 0, 0};
    else
      return std::nullopt;
    m = m * t;
  }
  return m;
}

// --- Colours -------------------------------------------------------------------------------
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

// --- Style cascade -------------------------------------------------------------------------
struct Style {
  std::optional<Rgba> fill = Rgba{0, 0, 0, 1};
  std::optional<Rgba> stroke;
  double stroke_width = 1, miter_limit = 4, fill_opacity = 1, stroke_opacity = 1;
  double opacity = 1;  // product of the ancestors' and own opacity (group opacity approximated)
  scene::FillRule fill_rule = scene::FillRule::NonZero;
  scene::LineJoin join = scene::LineJoin::Miter;
  scene::LineCap cap = scene::LineCap::Butt;
};

struct Context {
  const std::string& name;
  const std::string& text;
  SvgLoadStats& stats;
  std::set<std::string> warned_kinds;

  int line_of(const pugi::xml_node& n) const {
    const ptrdiff_t off = n.offset_debug();
    if (off < 0) return 0;
    return 1 + static_cast<int>(std::count(
                   text.begin(), text.begin() + std::min<ptrdiff_t>(off, text.size()), '\n'));
  }
  void warn(const pugi::xml_node& n, const std::string& what) {
    if (stats.warnings.size() >= kMaxSvgWarnings) {
      ++stats.warnings_dropped;
      return;
    }
    stats.warnings.push_back(Error{name, line_of(n), what}.to_string());
  }
};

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

// --- Path data (SVG 1.1 8.3) ---------------------------------------------------------------
struct PathBuilder {
  std::vector<Contour> contours;
  Vec2d cur, start;
  bool open = false;
  void move(Vec2d p) {
    contours.push_back({p, {}, false});
    cur = start = p;
    open = true;
  }
  void ensure() {  // a drawing command after Z starts at the subpath's start
    if (!open) move(cur);
  }
  void line(Vec2d p) {
    ensure();
    contours.back().segments.push_back({PathSegment::Kind::Line, {}, {}, p});
    cur = p;
  }
  void cubic(Vec2d c1, Vec2d c2, Vec2d p) {
    ensure();
    contours.back().segments.push_back({PathSegment::Kind::Cubic, c1, c2, p});
    cur = p;
  }
  void close() {
    if (open) contours.back().closed = true;
    cur = start;
    open = false;
  }
  // Elliptical arc from cur to p (SVG 1.1 F.6.5, out-of-range radii F.6.6).
  void arc(double rx, double ry, double phi_deg, bool large, bool sweep, Vec2d p) {
    const Vec2d p0 = cur;
    rx = std::fabs(rx);
    ry = std::fabs(ry);
    if (p0 == p) return;
    if (rx == 0 || ry == 0 || !std::isfinite(rx) || !std::isfinite(ry)) {
      line(p);
      return;
    }
    const double phi = phi_deg * kPi / 180, c = std::cos(phi), s = std::sin(phi);
    const double hx = (p0.x - p.x) / 2, hy = (p0.y - p.y) / 2;
    const double x1 = c * hx + s * hy, y1 = -s * hx + c * hy;
    const double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
    if (lambda > 1) {
      rx *= std::sqrt(lambda);
      ry *= std::sqrt(lambda);
    }
    const double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
    const double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
    double k = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0;
    if (large == sweep) k = -k;
    const double cx1 = k * rx * y1 / ry, cy1 = -k * ry * x1 / rx;
    const Vec2d centre{c * cx1 - s * cy1 + (p0.x + p.x) / 2, s * cx1 + c * cy1 + (p0.y + p.y) / 2};
    auto angle = [](double ux, double uy, double vx, double vy) {
      return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
    };
    const double t1 = angle(1, 0, (x1 - cx1) / rx, (y1 - cy1) / ry);
    double dt = angle((x1 - cx1) / rx, (y1 - cy1) / ry, (-x1 - cx1) / rx, (-y1 - cy1) / ry);
    if (!sweep && dt > 0) dt -= 2 * kPi;
    if (sweep && dt < 0) dt += 2 * kPi;
    if (!std::isfinite(dt) || !std::isfinite(t1)) {
      line(p);
      return;
    }
    const int n = std::max(1, static_cast<int>(std::ceil(std::fabs(dt) / (kPi / 2) - 1e-9)));
    const double step = dt / n, kk = 4.0 / 3.0 * std::tan(step / 4);
    auto point = [&](double t) {
      return Vec2d{centre.x + rx * c * std::cos(t) - ry * s * std::sin(t),
                   centre.y + rx * s * std::cos(t) + ry * c * std::sin(t)};
    };
    auto deriv = [&](double t) {
      return Vec2d{-rx * c * std::sin(t) - ry * s * std::cos(t),
                   -rx * s * std::sin(t) + ry * c * std::cos(t)};
    };
    double t = t1;
    for (int i = 0; i < n; ++i) {
      const double tn = t + step;
      const Vec2d a = point(t), b = i == n - 1 ? p : point(tn);
      cubic(a + deriv(t) * kk, b - deriv(tn) * kk, b);
      t = tn;
    }
  }
};

// Parses d into b. Returns an empty string, or what went wrong and where (the path keeps what
// came before the error).
std::string parse_path_data(const char* d, PathBuilder& b) {
  Scanner sc = scan(d);
  char cmd = 0;
  Vec2d last_ctrl;  // reflected by S (cubic) and T (quadratic)
  char last_kind = 0;
  while (!sc.done()) {
    const char* at = sc.p;
    if (std::isalpha(static_cast<unsigned char>(*sc.p))) {
      cmd = *sc.p++;
      if (!std::strchr("MmLlHhVvCcSsQqTtAaZz", cmd))
        return "unknown command '" + std::string(1, cmd) + "' at offset " + std::to_string(at - d);
      if (cmd == 'Z' || cmd == 'z') {
        b.close();
        last_kind = 'Z';
        sc.skip_sep();
        continue;
      }
    } else if (cmd == 0 || cmd == 'Z' || cmd == 'z') {
      return "expected a command at offset " + std::to_string(at - d);
    }
    if (!b.open && b.contours.empty() && cmd != 'M' && cmd != 'm')
      return "path data must start with M";
    const bool rel = std::islower(static_cast<unsigned char>(cmd));
    const Vec2d o = rel ? b.cur : Vec2d{};
    const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
    const int argc = up == 'M' || up == 'L' || up == 'T' ? 2
                     : up == 'H' || up == 'V'            ? 1
                     : up == 'C'                         ? 6
                     : up == 'S' || up == 'Q'            ? 4
                                                         : 7;
    double a[7];
    for (int i = 0; i < argc; ++i) {
      bool ok;
      if (up == 'A' && (i == 3 || i == 4)) {
        bool f = false;
        ok = sc.flag(f);
        a[i] = f;
      } else
        ok = sc.number(a[i]);
      if (!ok)
        return "bad or missing number for '" + std::string(1, cmd) + "' at offset " +
               std::to_string(sc.p - d);
      sc.skip_sep();
    }
    // The end point of the segment (H and V, with one argument, build theirs below).
    const Vec2d p = argc >= 2 ? Vec2d{o.x + a[argc - 2], o.y + a[argc - 1]} : b.cur;
    const Vec2d reflected =
        (last_kind == up || (up == 'S' && last_kind == 'C') || (up == 'T' && last_kind == 'Q'))
            ? b.cur * 2 - last_ctrl
            : b.cur;
    char kind = up;
    switch (up) {
      case 'M':
        b.move(p);
        cmd = rel ? 'l' : 'L';
        break;
      case 'L':
        b.line(p);
        break;
      case 'H':
        b.line({o.x + a[0], b.cur.y});
        break;
      case 'V':
        b.line({b.cur.x, (rel ? b.cur.y : 0) + a[0]});
        break;
      case 'C': {
        const Vec2d c2{o.x + a[2], o.y + a[3]};
        b.cubic({o.x + a[0], o.y + a[1]}, c2, p);
        last_ctrl = c2;
        break;
      }
      case 'S': {
        const Vec2d c2{o.x + a[0], o.y + a[1]};
        b.cubic(last_kind == 'C' || last_kind == 'S' ? reflected : b.cur, c2, p);
        last_ctrl = c2;
        kind = 'C';
        break;
      }
      case 'Q':
      case 'T': {
        const Vec2d q =
            up == 'Q' ? Vec2d{o.x + a[0], o.y + a[1]} : (last_kind == 'Q' ? reflected : b.cur);
        const Vec2d p0 = b.cur;  // degree elevation: exact
        b.cubic(p0 + (q - p0) * (2.0 / 3), p + (q - p) * (2.0 / 3), p);
        last_ctrl = q;
        kind = 'Q';
        break;
      }
      case 'A':
        b.arc(a[0], a[1], a[2], a[3] != 0, a[4] != 0, p);
        break;
    }
    if (up == 'M' || up == 'L' || up == 'H' || up == 'V' || up == 'A') kind = up;
    last_kind = kind;
  }
  return {};
}

// --- Shapes (SVG 1.1 9) --------------------------------------------------------------------
void ellipse_contours(PathBuilder& b, double cx, double cy, double rx, double ry) {
  const double kx = rx * kKappa, ky = ry * kKappa;
  b.move({cx + rx, cy});
  b.cubic({cx + rx, cy + ky}, {cx + kx, cy + ry}, {cx, cy + ry});
  b.cubic({cx - kx, cy + ry}, {cx - rx, cy + ky}, {cx - rx, cy});
  b.cubic({cx - rx, cy - ky}, {cx - kx, cy - ry}, {cx, cy - ry});
  b.cubic({cx + kx, cy - ry}, {cx + rx, cy - ky}, {cx + rx, cy});
  b.close();
}

// Builds the element's contours; returns an error message for unusable attributes.
std::string shape_contours(const pugi::xml_node& n, const std::string& kind, PathBuilder& b) {
  std::string bad;
  auto num = [&](const char* key, double fallback) {
    const auto a = n.attribute(key);
    if (!a) return fallback;
    const auto v = length(a.value());
    if (!v || !std::isfinite(*v)) {
      bad = std::string("bad ") + key + " '" + a.value() + "'";
      return fallback;
    }
    return *v;
  };
  if (kind == "rect") {
    const double x = num("x", 0), y = num("y", 0), w = num("width", 0), h = num("height", 0);
    double rx = num("rx", -1), ry = num("ry", -1);
    if (!bad.empty()) return bad;
    if (w < 0 || h < 0) return "negative width or height";
    if (w == 0 || h == 0) return {};  // disables rendering (SVG 1.1 9.2)
    if (rx < 0) rx = ry;
    if (ry < 0) ry = rx;
    rx = std::clamp(rx, 0.0, w / 2);
    ry = std::clamp(ry, 0.0, h / 2);
    if (rx == 0 || ry == 0) {
      b.move({x, y});
      b.line({x + w, y});
      b.line({x + w, y + h});
      b.line({x, y + h});
      b.close();
      return {};
    }
    const double kx = rx * kKappa, ky = ry * kKappa;
    b.move({x + rx, y});
    b.line({x + w - rx, y});
    b.cubic({x + w - rx + kx, y}, {x + w, y + ry - ky}, {x + w, y + ry});
    b.line({x + w, y + h - ry});
    b.cubic({x + w, y + h - ry + ky}, {x + w - rx + kx, y + h}, {x + w - rx, y + h});
    b.line({x + rx, y + h});
    b.cubic({x + rx - kx, y + h}, {x, y + h - ry + ky}, {x, y + h - ry});
    b.line({x, y + ry});
    b.cubic({x, y + ry - ky}, {x + rx - kx, y}, {x + rx, y});
    b.close();
  } else if (kind == "circle" || kind == "ellipse") {
    const double cx = num("cx", 0), cy = num("cy", 0);
    const double rx = kind == "circle" ? num("r", 0) : num("rx", 0);
    const double ry = kind == "circle" ? rx : num("ry", 0);
    if (!bad.empty()) return bad;
    if (rx < 0 || ry < 0) return "negative radius";
    if (rx > 0 && ry > 0) ellipse_contours(b, cx, cy, rx, ry);
  } else if (kind == "line") {
    const double x1 = num("x1", 0), y1 = num("y1", 0), x2 = num("x2", 0), y2 = num("y2", 0);
    if (!bad.empty()) return bad;
    b.move({x1, y1});
    b.line({x2, y2});
  } else if (kind == "polyline" || kind == "polygon") {
    Scanner sc = scan(n.attribute("points").value());
    double x, y;
    bool first = true;
    while (!sc.done()) {
      if (!sc.number(x))
        return "bad number in points at offset " +
               std::to_string(sc.p - n.attribute("points").value());
      sc.skip_sep();
      if (!sc.number(y)) return "odd number of coordinates in points";
      sc.skip_sep();
      if (first)
        b.move({x, y});
      else
        b.line({x, y});
      first = false;
    }
    if (kind == "polygon" && !first) b.close();
  } else if (kind == "path") {
    if (std::string e = parse_path_data(n.attribute("d").value(), b); !e.empty())
      return "path data: " + e;
  }
  return {};
}

Contour transformed(Contour c, const Affine2& m) {
  c.start = m.apply(c.start);
  for (PathSegment& s : c.segments) {
    s.c1 = m.apply(s.c1);
    s.c2 = m.apply(s.c2);
    s.to = m.apply(s.to);
  }
  return c;
}

Rgba with_alpha(Rgba c, double a) {
  c.a = static_cast<float>(c.a * a);
  return c;
}

}  // namespace

Result<scene::Drawing> parse_svg(const std::string& text, const std::string& name,
                                 SvgLoadStats* stats_out) {
  SvgLoadStats local;
  SvgLoadStats& stats = stats_out ? *stats_out : local;
  Context cx{name, text, stats, {}};
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed) {
    const int line =
        1 + static_cast<int>(std::count(
                text.begin(), text.begin() + std::clamp<ptrdiff_t>(parsed.offset, 0, text.size()),
                '\n'));
    return Error{name, line, std::string("malformed XML: ") + parsed.description()};
  }
  const pugi::xml_node root = doc.document_element();
  if (std::strcmp(root.name(), "svg") != 0)
    return Error{name, root ? cx.line_of(root) : 0, "the root element is not <svg>"};
  scene::Drawing d;
  const auto w = root.attribute("width"), h = root.attribute("height"),
             vb = root.attribute("viewBox");
  std::optional<double> width = w ? length(w.value()) : std::nullopt,
                        height = h ? length(h.value()) : std::nullopt;
  if ((w && !width) || (h && !height))
    return Error{name, cx.line_of(root),
                 "bad width or height (numbers with px, pt, pc, mm, cm or in)"};
  if (vb) {
    const auto v = number_list(vb.value());
    if (!v || v->size() != 4)
      return Error{name, cx.line_of(root), std::string("bad viewBox '") + vb.value() + "'"};
    d.view_x = (*v)[0], d.view_y = (*v)[1], d.view_width = (*v)[2], d.view_height = (*v)[3];
    if (!(d.view_width > 0 && d.view_height > 0) ||
        !std::isfinite(d.view_width * d.view_height * d.view_x * d.view_y))
      return Error{
          name, cx.line_of(root),
          std::string("viewBox '") + vb.value() + "' has a zero, negative or non-finite size"};
  }
  d.width = width.value_or(vb ? d.view_width : 300);
  d.height = height.value_or(vb ? d.view_height : 150);
  if (!(d.width > 0 && d.height > 0 && std::isfinite(d.width) && std::isfinite(d.height)))
    return Error{name, cx.line_of(root), "width and height must be positive and finite"};
  if (!vb) d.view_width = d.width, d.view_height = d.height;
  // preserveAspectRatio: the default xMidYMid meet, by growing the viewBox to the output's aspect.
  if (std::string(root.attribute("preserveAspectRatio").as_string("xMidYMid")).rfind("none", 0) !=
      0) {
    const double s = std::min(d.width / d.view_width, d.height / d.view_height);
    const double vw = d.width / s, vh = d.height / s;
    d.view_x -= (vw - d.view_width) / 2;
    d.view_y -= (vh - d.view_height) / 2;
    d.view_width = vw;
    d.view_height = vh;
  }
  struct Frame {
    pugi::xml_node node;
    Affine2 user_from_local;
    Style style;
  };
  std::vector<Frame> stack;
  Style root_style;
  apply_style(cx, root, root_style);
  for (pugi::xml_node c = root.last_child(); c; c = c.previous_sibling())
    if (c.type() == pugi::node_element) stack.push_back({c, Affine2{}, root_style});
  while (!stack.empty()) {
    Frame f = std::move(stack.back());
    stack.pop_back();
    ++stats.elements;
    const std::string kind = f.node.name();
    Affine2 m = f.user_from_local;
    if (auto t = f.node.attribute("transform")) {
      if (auto parsed_t = parse_transform(t.value()))
        m = m * *parsed_t;
      else {
        cx.warn(f.node, "<" + kind + "> skipped: bad transform '" + t.value() + "'");
        ++stats.shapes_skipped;
        continue;
      }
    }
    Style style = f.style;
    if (kind == "g") {
      apply_style(cx, f.node, style);
      for (pugi::xml_node c = f.node.last_child(); c; c = c.previous_sibling())
        if (c.type() == pugi::node_element) stack.push_back({c, m, style});
      continue;
    }
    static const std::set<std::string> kShapes = {"rect",     "circle",  "ellipse", "line",
                                                  "polyline", "polygon", "path"};
    if (!kShapes.count(kind)) {
      if (kind == "title" || kind == "desc" || kind == "metadata") continue;  // not rendered
      ++stats.elements_skipped;
      if (cx.warned_kinds.insert(kind).second)
        cx.warn(f.node, "unsupported element <" + kind + "> skipped (warned once per kind)");
      continue;
    }
    apply_style(cx, f.node, style);
    PathBuilder b;
    if (std::string e = shape_contours(f.node, kind, b); !e.empty()) {
      const bool is_path = e.rfind("path data", 0) == 0;
      cx.warn(f.node, "<" + kind + "> " + (is_path ? e + " (drawn up to there)" : "skipped: " + e));
      if (!is_path) {
        ++stats.shapes_skipped;
        continue;
      }
      ++stats.path_errors;
    }
    if (b.contours.empty()) continue;
    scene::DrawItem item;
    item.contours.reserve(b.contours.size());
    for (Contour& c : b.contours) item.contours.push_back(transformed(std::move(c), m));
    if (style.fill && kind != "line")  // a line encloses nothing
      item.fill = with_alpha(*style.fill, style.fill_opacity * style.opacity);
    item.fill_rule = style.fill_rule;
    if (style.stroke && style.stroke_width > 0) {
      const double scale = std::sqrt(std::fabs(m.determinant()));
      item.stroke =
          scene::StrokeStyle{with_alpha(*style.stroke, style.stroke_opacity * style.opacity),
                             style.stroke_width * scale, style.join, style.cap, style.miter_limit};
    }
    if (item.fill || item.stroke) d.items.push_back(std::move(item));
  }
  return d;
}

Result<scene::Drawing> load_svg(const std::string& path, SvgLoadStats* stats) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, 0, "cannot open file"};
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_svg(ss.str(), path, stats);
}

}  // namespace candela::io
