// SVG value syntax (SVG 1.1 4.2 numbers and lengths, 7.6 transform lists): text in, doubles,
// lengths in user units (absolute units at CSS 96 dpi) and affine transforms out. Numbers follow
// the SVG grammar ([+-] digits [. digits] [e [+-] digits]; no inf, nan or hex); one out of double
// range is +-HUGE_VAL, for the caller's finiteness checks.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "io/svg_detail.h"

namespace candela::io::svg_detail {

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

}  // namespace candela::io::svg_detail
