// The tessellator's first pass (tessellate.h): contours in, a planar arrangement out: distinct
// points, and edges that meet only at their end points, each carrying its winding (how many
// times the contours run along it from its top to its bottom, minus the times they run back).
// Top and bottom are in sweep order: increasing y, then increasing x (a sweep line tilted by
// an infinitesimal angle, so horizontal edges need no special case).
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "core/result.h"
#include "scene/drawing.h"

namespace candela::scene::tess {

struct ArrangedEdge {
  uint32_t top = 0, bottom = 0;
  int winding = 0;  // never 0: cancelled edges are removed
};

struct Arrangement {
  std::vector<Vec2d> points;
  std::vector<int64_t> source;  // per point: the first input point at it, -1 for a crossing
  std::vector<ArrangedEdge> edges;
  size_t contours_dropped = 0, crossings = 0;
};

constexpr bool sweep_before(Vec2d a, Vec2d b) {
  return a.y < b.y || (a.y == b.y && a.x < b.x);
}

Result<Arrangement> arrange(std::span<const std::vector<Vec2d>> contours, size_t max_points);

}  // namespace candela::scene::tess
