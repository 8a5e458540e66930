// Path flattening: a scene::Contour (lines and cubic Beziers, user space) and the pixel-from-user
// affine map in, a polyline in pixel space out. Control points are mapped first (affine maps
// preserve Beziers), then each cubic is split uniformly into n pieces with
//   n = ceil(sqrt(0.75 * M / tolerance)),  M = max(|p0 - 2p1 + p2|, |p1 - 2p2 + p3|),
// the bound max|B''| / (8 n^2) <= tolerance on the distance between the curve and its chords
// (|B''| <= 6 M), so the polyline stays within `tolerance` pixels of the curve. n is capped at
// kMaxCurvePieces so huge coordinates cannot make a curve cost unbounded work.
#pragma once
#include <vector>

#include "draw2d/polygon.h"
#include "scene/drawing.h"

namespace candela::draw2d {

constexpr double kFlattenTolerance =
    0.1;  // pixels: well below the 1/16-pixel-row AA sampling's visible error
constexpr int kMaxCurvePieces = 4096;

struct Polyline {
  std::vector<Vec2d> points;  // consecutive duplicates removed
  bool closed = false;
};

Polyline flatten_contour(const scene::Contour& contour, const scene::Affine2& pixel_from_user,
                         double tolerance = kFlattenTolerance);

}  // namespace candela::draw2d
