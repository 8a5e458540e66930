// Stroke outlines as unions of positively oriented pieces (see stroke.h).
#include "draw2d/stroke.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace candela::draw2d {
namespace {

void push_positive(Ring r, Polygon& out) {
  if (signed_area(r) < 0) std::reverse(r.begin(), r.end());
  out.push_back(std::move(r));
}

Vec2d unit(Vec2d v) {
  const double len = std::sqrt(dot(v, v));
  return len > 0 ? v * (1 / len) : Vec2d{};
}
Vec2d perp(Vec2d v) {
  return {-v.y, v.x};
}

}  // namespace

Ring disc(Vec2d c, double radius) {
  // Chord sagitta r (1 - cos(pi / n)) <= tolerance.
  const double ratio = std::clamp(1 - kFlattenTolerance / std::max(radius, 1e-9), -1.0, 1.0);
  const double step = 2 * std::acos(ratio);
  int n = step > 0 ? static_cast<int>(std::ceil(2 * std::numbers::pi / step)) : 8;
  n = std::clamp(n, 8, 1024);
  Ring r;
  r.reserve(size_t(n));
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    r.push_back({c.x + radius * std::cos(a), c.y + radius * std::sin(a)});
  }
  return r;
}

void stroke_polyline(const Polyline& line, const StrokeParams& p, Polygon& out) {
  const double hw = 0.5 * p.width;
  if (!(hw > 0)) return;
  const std::vector<Vec2d>& v = line.points;
  const size_t n = v.size();
  if (n == 0) return;
  if (n == 1) {
    if (line.closed) return;
    if (p.cap == scene::LineCap::Round) push_positive(disc(v[0], hw), out);
    if (p.cap == scene::LineCap::Square)
      push_positive({{v[0].x - hw, v[0].y - hw},
                     {v[0].x + hw, v[0].y - hw},
                     {v[0].x + hw, v[0].y + hw},
                     {v[0].x - hw, v[0].y + hw}},
                    out);
    return;
  }
  const size_t segments = line.closed ? n : n - 1;
  for (size_t k = 0; k < segments; ++k) {
    const Vec2d a = v[k], b = v[(k + 1) % n];
    const Vec2d nrm = perp(unit(b - a)) * hw;
    push_positive({a + nrm, b + nrm, b - nrm, a - nrm}, out);
  }
  // Joins at vertex k between segment (k-1 -> k) and (k -> k+1).
  const size_t first = line.closed ? 0 : 1, last = line.closed ? n : n - 1;
  for (size_t k = first; k < last; ++k) {
    const Vec2d prev = v[(k + n - 1) % n], at = v[k], next = v[(k + 1) % n];
    const Vec2d d0 = unit(at - prev), d1 = unit(next - at);
    const double turn = scene::cross(d0, d1);
    if (p.join == scene::LineJoin::Round) {
      push_positive(disc(at, hw), out);
      continue;
    }
    if (turn == 0 && dot(d0, d1) > 0) continue;  // straight on: the rectangles meet exactly
    // Outer side: opposite to the turn.
    const double side = turn > 0 ? -1 : 1;
    const Vec2d o0 = at + perp(d0) * (hw * side), o1 = at + perp(d1) * (hw * side);
    // Miter length / width = 1 / sin(theta / 2), theta the angle between the segments.
    const double cos_theta = std::clamp(-dot(d0, d1), -1.0, 1.0);
    const double sin_half = std::sqrt(std::max(0.0, (1 - cos_theta) * 0.5));
    if (p.join == scene::LineJoin::Miter && sin_half > 0 && 1 / sin_half <= p.miter_limit) {
      const Vec2d bisector = unit(unit(o0 - at) + unit(o1 - at));
      const Vec2d tip = at + bisector * (hw / sin_half);
      push_positive({at, o0, tip, o1}, out);
    } else {
      push_positive({at, o0, o1}, out);
    }
  }
  if (line.closed) return;
  const Vec2d ds = unit(v[1] - v[0]), de = unit(v[n - 1] - v[n - 2]);
  if (p.cap == scene::LineCap::Round) {
    push_positive(disc(v[0], hw), out);
    push_positive(disc(v[n - 1], hw), out);
  } else if (p.cap == scene::LineCap::Square) {
    const Vec2d ns = perp(ds) * hw, ne = perp(de) * hw;
    const Vec2d s0 = v[0] - ds * hw, e1 = v[n - 1] + de * hw;
    push_positive({v[0] + ns, v[0] - ns, s0 - ns, s0 + ns}, out);
    push_positive({v[n - 1] + ne, e1 + ne, e1 - ne, v[n - 1] - ne}, out);
  }
}

}  // namespace candela::draw2d
