// Rendering a scene::Drawing (the SVG model) onto a canvas: for each item in order, its
// contours are mapped to pixels through the viewBox (scene::pixel_from_user) and flattened
// (flatten.h); the fill is the area-coverage fill (coverage_fill.h) of all contours under the
// item's fill rule (open contours closed implicitly); the stroke is the outline of
// stroke.h filled nonzero; both are blended source-over (canvas.h: in sRGB as SVG specifies, or
// in linear light), fill first.
// Options select the aliased scanline fill instead, for comparison. Contours with non-finite
// or out-of-range coordinates are skipped and counted.
#pragma once
#include <cstddef>

#include "core/limits.h"
#include "core/result.h"
#include "draw2d/canvas.h"
#include "scene/drawing.h"

namespace candela::draw2d {

struct DrawingRenderOptions {
  bool antialias = true;
  scene::Rgba background{0, 0, 0, 0};  // transparent
  Blending blending = Blending::Srgb;  // the space colours are composited in (canvas.h)
  // The canvas (kCanvasBytesPerPixel a pixel, with its 8-bit copy) must fit: checked before it
  // is allocated (core/limits.h).
  uint64_t max_memory_bytes = Limits{}.max_memory_bytes;
};
// A canvas pixel (RGBA floats) and the same pixel encoded to 8 bits for writing.
constexpr uint64_t kCanvasBytesPerPixel = sizeof(CanvasRgba) + 4;

struct DrawingRenderStats {
  size_t items = 0, fills = 0, strokes = 0;
  size_t polyline_points = 0;   // after flattening
  size_t contours_skipped = 0;  // non-finite or beyond kMaxFillCoordinate
};

// Errors: bad output size, a canvas over the memory limit, or a drawing without a positive
// finite viewBox.
Result<Canvas> render_drawing(const scene::Drawing& drawing, int width, int height,
                              const DrawingRenderOptions& options = {},
                              DrawingRenderStats* stats = nullptr);

}  // namespace candela::draw2d
