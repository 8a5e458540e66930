// Stroking: a polyline in pixel space (open or closed), a width and join/cap styles in, a
// polygon out whose nonzero fill is the stroke's outline (the SVG stroke geometry). Built as a
// union of simple pieces, each ring oriented with positive area so their windings add and never
// cancel: a rectangle per segment (butt ends), a join piece at each interior vertex on the outer
// side of the turn (bevel: triangle; miter: quadrilateral up to the miter point, a bevel when
// miter length / width exceeds the limit; round: a disc), and caps at the ends of an open
// polyline (butt: none; square: a half-width extension; round: a disc). A zero-length open
// polyline draws a dot with round or square caps and nothing with butt caps, as SVG says.
// Discs are regular polygons whose chords stay within kFlattenTolerance of the circle.
#pragma once
#include "draw2d/flatten.h"
#include "draw2d/polygon.h"
#include "scene/drawing.h"

namespace candela::draw2d {

struct StrokeParams {
  double width = 1;
  scene::LineJoin join = scene::LineJoin::Miter;
  scene::LineCap cap = scene::LineCap::Butt;
  double miter_limit = 4;
};

// Appends the stroke's rings to out (fill them with FillRule::NonZero).
void stroke_polyline(const Polyline& line, const StrokeParams& params, Polygon& out);

// A circle as a regular polygon, positive orientation (used for round joins and caps).
Ring disc(Vec2d centre, double radius);

}  // namespace candela::draw2d
