// Drawing -> canvas (see render_drawing.h): flatten, fill, stroke, blend, item by item.
#include "draw2d/render_drawing.h"

#include <cmath>

#include "draw2d/coverage_fill.h"
#include "draw2d/flatten.h"
#include "draw2d/polygon_clip.h"
#include "draw2d/polygon_fill.h"
#include "draw2d/stroke.h"

namespace candela::draw2d {
namespace {

bool usable(const Polyline& p) {
  for (const Vec2d& v : p.points)
    if (!(std::fabs(v.x) <= kMaxFillCoordinate && std::fabs(v.y) <= kMaxFillCoordinate))
      return false;
  return true;
}

}  // namespace

Result<Canvas> render_drawing(const scene::Drawing& d, int width, int height,
                              const DrawingRenderOptions& o, DrawingRenderStats* stats_out) {
  if (!(d.view_width > 0 && d.view_height > 0 && std::isfinite(d.view_width) &&
        std::isfinite(d.view_height) && std::isfinite(d.view_x) && std::isfinite(d.view_y)))
    return Error{"", 0, "the drawing has no positive, finite viewBox"};
  if (width > 0 && height > 0) {
    Budget budget(Limits{.max_memory_bytes = o.max_memory_bytes});
    if (auto ok =
            budget.charge(uint64_t(width) * uint64_t(height) * kCanvasBytesPerPixel, "",
                          "a " + std::to_string(width) + "x" + std::to_string(height) + " canvas");
        !ok)
      return ok.error();
  }
  auto made = make_canvas(width, height, canvas_paint(o.background, o.blending), o.blending);
  if (!made) return made.error();
  Canvas c = std::move(made).value();
  DrawingRenderStats stats;
  const scene::Affine2 m = scene::pixel_from_user(d, width, height);
  const double scale = std::sqrt(std::fabs(m.determinant()));
  CoverageScratch cov;
  FillScratch fill;
  std::vector<Polyline> lines;
  Polygon poly;
  auto paint_polygon = [&](const Polygon& p, FillRule rule, const CanvasRgba& paint) {
    if (o.antialias)
      coverage_fill(p, rule, c.scissor, cov, [&](int y, int x0, int x1, const float* k) {
        blend_row(c, y, x0, x1, k, paint);
      });
    else
      scanline_fill(p, rule, c.scissor, fill,
                    [&](int y, int x0, int x1) { blend_span(c, y, x0, x1, paint); });
  };
  for (const scene::DrawItem& item : d.items) {
    ++stats.items;
    lines.clear();
    for (const scene::Contour& contour : item.contours) {
      Polyline p = flatten_contour(contour, m);
      if (!usable(p)) {
        ++stats.contours_skipped;
        continue;
      }
      stats.polyline_points += p.points.size();
      lines.push_back(std::move(p));
    }
    if (item.fill && item.fill->a > 0) {
      poly.clear();
      for (const Polyline& p : lines)
        if (p.points.size() >= 3) poly.push_back(p.points);
      if (!poly.empty()) {
        paint_polygon(poly, item.fill_rule, canvas_paint(*item.fill, o.blending));
        ++stats.fills;
      }
    }
    if (item.stroke && item.stroke->color.a > 0 && item.stroke->width > 0) {
      const StrokeParams sp{item.stroke->width * scale, item.stroke->join, item.stroke->cap,
                            item.stroke->miter_limit};
      poly.clear();
      for (const Polyline& p : lines) stroke_polyline(p, sp, poly);
      if (!poly.empty()) {
        paint_polygon(poly, FillRule::NonZero, canvas_paint(item.stroke->color, o.blending));
        ++stats.strokes;
      }
    }
  }
  if (stats_out) *stats_out = stats;
  return c;
}

}  // namespace candela::draw2d
