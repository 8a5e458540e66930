// Tessellation of 2D contours into triangles (the GLU tessellator's job: gluTessBeginPolygon,
// contours, GLU_TESS_WINDING_*). In: contours (closed polylines, the last point joins the first;
// holes, self-intersections, collinear and repeated points allowed) and a winding rule
// (FillRule: odd, nonzero, positive, negative, abs >= 2). Out: triangles that cover exactly
// the points whose winding number the rule keeps, without overlap, each counter-clockwise
// (positive scene::cross, the sign of signed_area of a ring with winding +1 inside).
// Winding number of a point: how many times the contours go around it in the positive sense
// (the sense of (0,0) (1,0) (1,1) (0,1)), the number draw2d's scanline fill uses.
//
// Algorithm (tessellate.cpp, tessellate_arrange.cpp), the one of GLU's libtess in two passes:
// 1. Arrangement: repeated points are merged, every edge is split where it crosses or touches
//    another (a new vertex at each crossing, computed in double), overlapping collinear edges
//    become one edge carrying the sum of their windings, and edges whose windings cancel go.
// 2. One sweep over the vertices in (y, x) order keeps the edges crossing the sweep line in
//    order, with the winding number of each region between two of them; each region the rule
//    keeps is a y-monotone polygon under construction, cut by a diagonal at split and merge
//    vertices (de Berg et al., "Computational Geometry", 3.2), and triangulated as its
//    vertices arrive by the stack algorithm for monotone polygons (ibid. 3.3).
// Why this one: it outputs the input vertices (plus one per crossing) and no others, so an
// OBJ face keeps its vertex indices and neighbours stay watertight, in O((n + k) log n) for n
// vertices and k crossings (the crossing search is O(n^2) in the worst case, pruned by y).
//
// Exactness: the predicates are double orientation tests, exact for inputs whose coordinates
// are integers or dyadic fractions below 2^26 in magnitude (the products then need no
// rounding). Crossing points are rounded to double; the output's area equals the region's
// area to that rounding, and exactly when the crossing points are representable (tests).
// Bad input is data: contours with a non-finite or too large coordinate are dropped and
// counted; more than kMaxTessellateVertices points in all is an Error; an arrangement the
// sweep finds inconsistent (rounded crossings of nearly concurrent edges) is an Error, so the
// caller drops the polygon and counts it rather than drawing something wrong.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/result.h"
#include "scene/drawing.h"

namespace candela::scene {

// Far beyond any face or path (a mesh's faces have at most 255 corners, SVG paths a few
// thousand points), small enough that a refused count is reported before memory is taken.
inline constexpr size_t kMaxTessellateVertices = size_t(1) << 22;
// |x|, |y| above this are dropped: cross products of differences then stay finite (< 1e300).
inline constexpr double kMaxTessellateCoordinate = 1e149;

struct Tessellation {
  std::vector<Vec2d> vertices;  // the merged input points, then the crossings
  std::vector<int64_t> source;  // per vertex: input point index, -1 for a crossing
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise (positive cross)
  size_t contours_dropped = 0;                     // non-finite or beyond kMaxTessellateCoordinate
  size_t crossings = 0;                            // vertices made where edges cross
};

// Input point index k is the k-th point of the contours read in order. More than max_points
// points in all is an Error.
Result<Tessellation> tessellate(std::span<const std::vector<Vec2d>> contours, FillRule rule,
                                size_t max_points = kMaxTessellateVertices);

// Twice the signed area of triangle (a, b, c): positive when counter-clockwise.
inline double orient2d(Vec2d a, Vec2d b, Vec2d c) {
  return cross(b - a, c - a);
}

}  // namespace candela::scene
