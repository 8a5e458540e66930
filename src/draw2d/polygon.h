// Shared 2D geometry types of draw2d: points in pixel space (x right, y down, pixel (i, j)
// covering [i, i+1) x [j, j+1), centre at (i + 0.5, j + 0.5)), rings (closed vertex loops) and
// polygons (several rings: holes and self-intersections allowed, the fill rule decides).
#pragma once
#include <vector>

#include "scene/drawing.h"

namespace candela::draw2d {

using scene::FillRule;
using scene::Vec2d;
using Ring = std::vector<Vec2d>;  // implicitly closed: the last vertex joins the first
using Polygon = std::vector<Ring>;

// Integer pixel rectangle [x0, x1) x [y0, y1): the canvas or a scissor box.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

// Shoelace area; positive when the ring turns clockwise on screen (counter-clockwise in y-up
// axes), i.e. positive for (0,0) (1,0) (1,1) (0,1).
inline double signed_area(const Ring& r) {
  double a = 0;
  for (size_t i = 0, n = r.size(); i < n; ++i) a += scene::cross(r[i], r[(i + 1) % n]);
  return 0.5 * a;
}

}  // namespace candela::draw2d
