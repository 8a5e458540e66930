// draw_svg (candela/drawing.h): io's SVG reader, draw2d's renderer, the size rule of `candela
// draw` (one side given: the other follows the drawing's aspect).
#include <candela/drawing.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/timer.h"
#include "draw2d/render_drawing.h"
#include "io/svg.h"
#include "render/errors.h"

namespace candela {

DrawingImage draw_svg(const std::string& path, const DrawOptions& o) {
  Stopwatch total;
  if (o.width < 0 || o.height < 0) api::raise("draw: width and height must not be negative");
  DrawingImage out;
  io::SvgLoadStats load;
  auto drawing = io::load_svg(path, &load);
  out.warnings = load.warnings;
  if (load.warnings_dropped)
    out.warnings.push_back(std::to_string(load.warnings_dropped) + " more warnings");
  if (!drawing) api::raise(drawing.error());
  const double ms_load = total.milliseconds();
  const scene::Drawing& d = *drawing;
  int w = 0, h = 0;
  if (o.width && o.height)
    w = o.width, h = o.height;
  else if (o.width)
    w = o.width, h = std::max(1, int(std::lround(o.width * d.height / d.width)));
  else if (o.height)
    h = o.height, w = std::max(1, int(std::lround(o.height * d.width / d.height)));
  else
    w = int(std::ceil(std::min(d.width, 1e9))), h = int(std::ceil(std::min(d.height, 1e9)));
  draw2d::DrawingRenderOptions ro;
  ro.antialias = o.antialias;
  if (!o.background.empty()) {
    const std::string probe =
        "<svg xmlns='http://www.w3.org/2000/svg' width='1' height='1'><rect width='1' height='1' "
        "fill='" +
        o.background + "'/></svg>";
    auto bg = io::parse_svg(probe, "background");
    if (!bg || bg->items.empty() || !bg->items[0].fill)
      api::raise("background: cannot read colour '" + o.background + "'");
    ro.background = *bg->items[0].fill;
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
