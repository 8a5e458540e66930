// The SVG reader's pieces (io/svg.cpp walks the document; not a public interface of io/):
//   svg_values.cpp  the number grammar, number lists, lengths with units, transform lists
//   svg_style.cpp   colours and the presentation-attribute / style cascade
//   svg_path.cpp    path data and the basic shapes as contours in user space
// Values that do not parse give nullopt, or an error message, and the caller decides: a bad
// shape is skipped and counted, path data is drawn up to the first error (SVG 1.1 F.2).
#pragma once
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <pugixml.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/limits.h"
#include "io/svg.h"
#include "scene/drawing.h"

namespace candela::io::svg_detail {

using scene::Affine2;
using scene::Contour;
using scene::PathSegment;
using scene::Rgba;
using scene::Vec2d;
constexpr double kPi = 3.14159265358979323846;

// --- Values (svg_values.cpp) -----------------------------------------------------------------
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
};

Scanner scan(const char* s);
std::optional<std::vector<double>> number_list(const char* s);
// A length in user units: a number with an optional absolute unit (CSS 96 dpi).
std::optional<double> length(const char* s);
// A transform list (SVG 1.1 7.6): matrix, translate, scale, rotate, skewX, skewY.
std::optional<Affine2> parse_transform(const char* s);

// --- Styles (svg_style.cpp) ------------------------------------------------------------------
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

  int line_of(const pugi::xml_node& n) const;
  // A warning naming the file and the element's line; at most kMaxSvgWarnings, then counted.
  void warn(const pugi::xml_node& n, const std::string& what);
};

std::optional<Rgba> parse_color(std::string s);
// Applies the element's presentation attributes, then its style="" declarations, to s; values
// that are not understood are warned about and leave s as it was.
void apply_style(Context& cx, const pugi::xml_node& n, Style& s);

// --- Paths and shapes (svg_path.cpp) ---------------------------------------------------------
struct PathBuilder {
  std::vector<Contour> contours;
  Vec2d cur, start;
  bool open = false;
  // Segments (and contours) are charged to the budget a block at a time as they are added (a
  // path of 10^8 commands is 4.8 GB of segments), the rest by finish(); once the budget refuses,
  // over_budget holds the error and nothing more is added.
  Budget* budget = nullptr;
  std::string file;
  size_t segments = 0, charged = 0;
  std::optional<Error> over_budget;
  static constexpr size_t kSegmentBlock = size_t{1} << 16;

  bool charge_segments(size_t n) {
    if (auto ok = budget->charge(n * sizeof(PathSegment), file, "path segments"); !ok) {
      over_budget = ok.error();
      return false;
    }
    charged += n;
    return true;
  }
  bool charge() {
    if (over_budget) return false;
    ++segments;
    return !budget || segments - charged < kSegmentBlock || charge_segments(segments - charged);
  }
  // Charges what is left; false (over_budget set) when the budget refuses it.
  bool finish() { return !over_budget && (!budget || charge_segments(segments - charged)); }
  void move(Vec2d p) {
    if (!charge()) return;
    contours.push_back({p, {}, false});
    cur = start = p;
    open = true;
  }
  void ensure() {  // a drawing command after Z starts at the subpath's start
    if (!open) move(cur);
  }
  void line(Vec2d p) {
    ensure();
    if (!charge()) return;
    contours.back().segments.push_back({PathSegment::Kind::Line, {}, {}, p});
    cur = p;
  }
  void cubic(Vec2d c1, Vec2d c2, Vec2d p) {
    ensure();
    if (!charge()) return;
    contours.back().segments.push_back({PathSegment::Kind::Cubic, c1, c2, p});
    cur = p;
  }
  void close() {
    if (open) contours.back().closed = true;
    cur = start;
    open = false;
  }
  // Elliptical arc from cur to p (SVG 1.1 F.6.5, out-of-range radii F.6.6).
  void arc(double rx, double ry, double phi_deg, bool large, bool sweep, Vec2d p);
};

// Parses path data d into b. Returns an empty string, or what went wrong and where (the path
// keeps what came before the error). Also the scene file's "path" shape (scene_json_path.cpp).
std::string parse_path_data(const char* d, PathBuilder& b);

// Builds the element's contours; returns an error message for unusable attributes (for path
// data, "path data: ..." with what came before the error kept in b).
std::string shape_contours(const pugi::xml_node& n, const std::string& kind, PathBuilder& b);

}  // namespace candela::io::svg_detail
