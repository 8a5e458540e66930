// The draw subcommand: candela::draw_svg -> candela::write_image, reporting
// warnings and counts.
#include "draw_command.h"

#include <candela/candela.h>

#include <cstdio>

#include "cli_options.h"

namespace candela::app {

CLI::App* add_draw_command(CLI::App& app, DrawCommand& c) {
  auto* cmd = app.add_subcommand("draw", "rasterize an SVG drawing (subset: docs/svg.md) to PNG");
  cmd->add_option("drawing", c.input, "SVG file")->required();
  cmd->add_option("-o,--output", c.output, "output PNG")->capture_default_str();
  add_int(*cmd, "--width", c.width, 1, 16384, "output width (default: the drawing's)");
  add_int(*cmd, "--height", c.height, 1, 16384, "output height (default: the drawing's)");
  cmd->add_flag("--aliased", c.aliased,
                "aliased scanline fill (top-left rule) instead of area coverage");
  cmd->add_option("--background", c.background,
                  "background colour, e.g. white or #rrggbb (default: transparent)");
  cmd->add_flag("--stats", c.stats, "print counts and timings");
  return cmd;
}

int run_draw(const DrawCommand& c) {
  DrawOptions o;
  o.width = c.width, o.height = c.height;
  o.antialias = !c.aliased;
  o.background = c.background;
  try {
    const DrawingImage d = draw_svg(c.input, o);
    for (const std::string& w : d.warnings)
      std::fprintf(stderr, "candela: warning: %s\n", w.c_str());
    ImageData im;
    im.width = d.width, im.height = d.height, im.channels = 4;
    im.u8 = d.rgba;
    write_image(c.output, im);
    if (c.stats) std::fputs(d.report.c_str(), stderr);
  } catch (const Exception& e) {
    std::fprintf(stderr, "candela: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace candela::app
