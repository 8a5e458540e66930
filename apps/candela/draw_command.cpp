// The draw subcommand: load_svg -> render_drawing -> write_png, reporting warnings and counts.
#include "draw_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/timer.h"
#include "draw2d/render_drawing.h"
#include "io/image_file.h"
#include "io/svg.h"
#include "limit_options.h"

namespace candela::app {

CLI::App* add_draw_command(CLI::App& app, DrawOptions& o) {
  auto* cmd = app.add_subcommand("draw", "rasterize an SVG drawing (subset: docs/svg.md) to PNG");
  cmd->add_option("drawing", o.input, "SVG file")->required();
  cmd->add_option("-o,--output", o.output, "output PNG")->capture_default_str();
  cmd->add_option("--width", o.width, "output width (default: the drawing's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--height", o.height, "output height (default: the drawing's)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--aliased", o.aliased,
                "aliased scanline fill (top-left rule) instead of area coverage");
  cmd->add_option("--background", o.background,
                  "background colour, e.g. white or #rrggbb (default: transparent)");
  cmd->add_flag("--stats", o.stats, "print counts and timings");
  add_memory_option(*cmd, o.limits);
  return cmd;
}

int run_draw(const DrawOptions& o) {
  Stopwatch total;
  io::SvgLoadStats load;
  auto drawing = io::load_svg(o.input, &load, o.limits);
  for (const std::string& w : load.warnings)
    std::fprintf(stderr, "candela: warning: %s\n", w.c_str());
  if (load.warnings_dropped)
    std::fprintf(stderr, "candela: warning: %zu more warnings\n", load.warnings_dropped);
  if (!drawing) {
    std::fprintf(stderr, "candela: %s\n", drawing.error().to_string().c_str());
    return 1;
  }
  const double ms_load = total.milliseconds();
  const scene::Drawing& d = *drawing;
  // Sizes in double, clamped before the conversion to int (beyond kMaxImageSize the canvas
  // refuses them by name).
  const auto side = [](double v) {
    return int(std::clamp(std::ceil(v), 1.0, double(kMaxImageSize) + 1));
  };
  int w = 0, h = 0;
  if (o.width && o.height)
    w = *o.width, h = *o.height;
  else if (o.width)
    w = *o.width, h = side(std::round(*o.width * d.height / d.width));
  else if (o.height)
    h = *o.height, w = side(std::round(*o.height * d.width / d.height));
  else
    w = side(d.width), h = side(d.height);
  draw2d::DrawingRenderOptions ro;
  ro.antialias = !o.aliased;
  ro.max_memory_bytes = o.limits.max_memory_bytes;
  if (!o.background.empty()) {
    const auto bg = io::parse_svg_color(o.background);
    if (!bg) {
      std::fprintf(stderr,
                   "candela: --background: cannot read colour '%s' (#rgb, #rrggbb, rgb(r, g, b) "
                   "or a colour name)\n",
                   o.background.c_str());
      return 2;
    }
    ro.background = *bg;
  }
  draw2d::DrawingRenderStats rs;
  Stopwatch render_time;
  auto canvas = draw2d::render_drawing(d, w, h, ro, &rs);
  if (!canvas) {
    std::fprintf(stderr, "candela: %s: %s\n", o.input.c_str(), canvas.error().message.c_str());
    return 1;
  }
  const double ms_render = render_time.milliseconds();
  if (auto wr = io::write_png(o.output, draw2d::to_image8(*canvas)); !wr) {
    std::fprintf(stderr, "candela: %s\n", wr.error().to_string().c_str());
    return 1;
  }
  if (rs.contours_skipped)
    std::fprintf(stderr,
                 "candela: warning: %s: %zu contours skipped (non-finite or huge coordinates)\n",
                 o.input.c_str(), rs.contours_skipped);
  if (o.stats)
    std::fprintf(stderr,
                 "load:   %zu elements, %zu unsupported skipped, %zu shapes skipped, %zu path "
                 "errors  %8.2f ms\n"
                 "render: %dx%d, %zu items (%zu fills, %zu strokes), %zu points after flattening  "
                 "%8.2f ms\n",
                 load.elements, load.elements_skipped, load.shapes_skipped, load.path_errors,
                 ms_load, w, h, rs.items, rs.fills, rs.strokes, rs.polyline_points, ms_render);
  return 0;
}

}  // namespace candela::app
