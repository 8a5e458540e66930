// draw_svg (candela/drawing.h): io's SVG reader, draw2d's renderer, the size rule of `candela
// draw` (one side given: the other follows the drawing's aspect).
#include <candela/drawing.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/fixed.h"
#include "core/limits.h"
#include "core/timer.h"
#include "draw2d/render_drawing.h"
#include "io/svg.h"
#include "render/errors.h"

namespace candela {

bool is_svg_color(const std::string& text) {
  return io::parse_svg_color(text).has_value();
}

DrawingImage draw_svg(const std::string& path, const DrawOptions& o) {
  Stopwatch total;
  if (o.width < 0 || o.height < 0) api::raise("draw: width and height must not be negative");
  DrawingImage out;
  io::SvgLoadStats load;
  Limits limits;
  limits.max_memory_bytes = o.max_memory_bytes;
  auto drawing = io::load_svg(path, &load, limits);
  out.warnings = load.warnings;
  if (load.warnings_dropped)
    out.warnings.push_back(std::to_string(load.warnings_dropped) + " more warnings");
  if (!drawing) api::raise(drawing.error());
  const double ms_load = total.milliseconds();
  const scene::Drawing& d = *drawing;
  // Sizes in double, clamped before the conversion to int (beyond kMaxImageSize the canvas
  // refuses them by name).
  const auto side = [](double v) {
    return int(std::clamp(std::ceil(v), 1.0, double(kMaxImageSize) + 1));
  };
  int w = 0, h = 0;
  if (o.width && o.height)
    w = o.width, h = o.height;
  else if (o.width)
    w = o.width, h = side(std::round(o.width * d.height / d.width));
  else if (o.height)
    h = o.height, w = side(std::round(o.height * d.width / d.height));
  else
    w = side(d.width), h = side(d.height);
  draw2d::DrawingRenderOptions ro;
  ro.antialias = o.antialias;
  ro.blending =
      o.blending == DrawBlending::Linear ? draw2d::Blending::Linear : draw2d::Blending::Srgb;
  ro.max_memory_bytes = o.max_memory_bytes;
  if (!o.background.empty()) {
    // Read as a colour value, never spliced into markup.
    const auto bg = io::parse_svg_color(o.background);
    if (!bg)
      api::raise("background: cannot read colour '" + o.background +
                 "' (#rgb, #rrggbb, rgb(r, g, b) or a colour name)");
    ro.background = *bg;
  }
  draw2d::DrawingRenderStats rs;
  Stopwatch render_time;
  auto canvas = draw2d::render_drawing(d, w, h, ro, &rs);
  if (!canvas) api::raise(Error{path, 0, canvas.error().message});
  const double ms_render = render_time.milliseconds();
  const Image8 image = draw2d::to_image8(*canvas);
  out.width = image.width, out.height = image.height;
  out.rgba = image.pixels;
  if (rs.contours_skipped)
    out.warnings.push_back(path + ": " + std::to_string(rs.contours_skipped) +
                           " contours skipped (non-finite or huge coordinates)");
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "load:   %zu elements, %zu unsupported skipped, %zu shapes skipped, %zu path "
                "errors  %8.2f ms\n"
                "render: %dx%d, %zu items (%zu fills, %zu strokes), %zu points after flattening  "
                "%8.2f ms\n",
                load.elements, load.elements_skipped, load.shapes_skipped, load.path_errors,
                ms_load, w, h, rs.items, rs.fills, rs.strokes, rs.polyline_points, ms_render);
  out.report = buf;
  return out;
}

}  // namespace candela
