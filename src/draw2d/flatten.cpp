// Uniform-subdivision flattening of cubic Beziers with the a-priori piece count of flatten.h.
#include "draw2d/flatten.h"

#include <algorithm>
#include <cmath>

namespace candela::draw2d {

Polyline flatten_contour(const scene::Contour& contour, const scene::Affine2& m, double tolerance) {
  Polyline out;
  out.closed = contour.closed;
  auto push = [&](Vec2d p) {
    if (out.points.empty() || !(out.points.back() == p)) out.points.push_back(p);
  };
  Vec2d p0 = m.apply(contour.start);
  push(p0);
  for (const scene::PathSegment& s : contour.segments) {
    const Vec2d to = m.apply(s.to);
    if (s.kind == scene::PathSegment::Kind::Line) {
      push(to);
      p0 = to;
      continue;
    }
    const Vec2d p1 = m.apply(s.c1), p2 = m.apply(s.c2);
    const Vec2d dd1 = p0 - p1 * 2 + p2, dd2 = p1 - p2 * 2 + to;
    const double mm = std::sqrt(std::max(dot(dd1, dd1), dot(dd2, dd2)));
    double nf = std::ceil(std::sqrt(0.75 * mm / tolerance));
    if (!(nf >= 1)) nf = 1;  // also NaN
    const int n = static_cast<int>(std::min<double>(nf, kMaxCurvePieces));
    for (int k = 1; k < n; ++k) {
      const double t = double(k) / n, u = 1 - t;
      push(p0 * (u * u * u) + p1 * (3 * u * u * t) + p2 * (3 * u * t * t) + to * (t * t * t));
    }
    push(to);
    p0 = to;
  }
  if (out.closed && out.points.size() > 1 && out.points.back() == out.points.front())
    out.points.pop_back();
  return out;
}

}  // namespace candela::draw2d
