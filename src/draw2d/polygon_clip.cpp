// Sutherland-Hodgman clipping (see polygon_clip.h): one pass per window edge over the current
// vertex list, emitting for each subject edge (s -> p): p if inside; the crossing point when the
// edge crosses the boundary, computed from the inside end.
#include "draw2d/polygon_clip.h"

#include <cmath>

namespace candela::draw2d {
namespace {

template <class Distance>
void clip_pass(const Ring& in, Ring& out, Distance&& dist) {
  out.clear();
  const size_t n = in.size();
  if (n == 0) return;
  Vec2d s = in[n - 1];
  double ds = dist(s);
  for (size_t k = 0; k < n; ++k) {
    const Vec2d p = in[k];
    const double dp = dist(p);
    const bool s_in = ds >= 0, p_in = dp >= 0;
    if (s_in != p_in) {
      // From the inside vertex toward the outside one: t = d_in / (d_in - d_out).
      const Vec2d vi = s_in ? s : p, vo = s_in ? p : s;
      const double di = s_in ? ds : dp, dout = s_in ? dp : ds;
      out.push_back(vi + (vo - vi) * (di / (di - dout)));
    }
    if (p_in) out.push_back(p);
    s = p;
    ds = dp;
  }
}

}  // namespace

Ring clip_polygon_convex(const Ring& subject, const Ring& window) {
  const double orientation = signed_area(window) >= 0 ? 1.0 : -1.0;
  Ring a = subject, b;
  for (size_t i = 0, n = window.size(); i < n && !a.empty(); ++i) {
    const Vec2d w0 = window[i], w1 = window[(i + 1) % n];
    // Positive on the interior side: cross(edge, p - w0) has the sign of the ring's area.
    clip_pass(a, b, [&](Vec2d p) { return orientation * scene::cross(w1 - w0, p - w0); });
    std::swap(a, b);
  }
  return a;
}

Ring clip_polygon_rect(const Ring& subject, const ClipRect& r) {
  Ring a = subject, b;
  clip_pass(a, b, [&](Vec2d p) { return p.x - r.x0; });
  clip_pass(b, a, [&](Vec2d p) { return r.x1 - p.x; });
  clip_pass(a, b, [&](Vec2d p) { return p.y - r.y0; });
  clip_pass(b, a, [&](Vec2d p) { return r.y1 - p.y; });
  return a;
}

Polygon clip_rings_rect(const Polygon& p, const ClipRect& r, const ClipRect& keep,
                        size_t* dropped) {
  Polygon out;
  out.reserve(p.size());
  for (const Ring& ring : p) {
    bool finite = true, inside = true;
    for (const Vec2d& v : ring) {
      if (!(std::fabs(v.x) <= kMaxFillCoordinate && std::fabs(v.y) <= kMaxFillCoordinate)) {
        finite = false;
        break;
      }
      inside = inside && v.x >= keep.x0 && v.x <= keep.x1 && v.y >= keep.y0 && v.y <= keep.y1;
    }
    if (!finite) {
      if (dropped) ++*dropped;
      continue;
    }
    if (ring.size() < 3) continue;
    if (inside)
      out.push_back(ring);
    else if (Ring c = clip_polygon_rect(ring, r); c.size() >= 3)
      out.push_back(std::move(c));
  }
  return out;
}

}  // namespace candela::draw2d
