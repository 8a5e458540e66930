// The draw subcommand: candela::draw_svg -> candela::write_image, reporting
// warnings and counts.
#include "draw_command.h"

#include <candela/candela.h>

#include <cstdio>

#include "cli_options.h"
#include "limit_options.h"

namespace candela::app {

CLI::App* add_draw_command(CLI::App& app, DrawCommand& c) {
  auto* cmd = app.add_subcommand("draw", "rasterize an SVG drawing (subset: docs/svg.md) to PNG");
  cmd->add_option("drawing", c.input, "SVG file")->required();
  cmd->add_option("-o,--output", c.output, "output PNG")->capture_default_str();
  add_int(*cmd, "--width", c.width, 1, 16384, "output width (default: the drawing's)");
  add_int(*cmd, "--height", c.height, 1, 16384, "output height (default: the drawing's)");
  cmd->add_flag("--aliased", c.aliased,
                "aliased scanline fill (top-left rule) instead of area coverage");
  add_enum(*cmd, "--blending", c.blending,
           {{"srgb", DrawBlending::Srgb}, {"linear", DrawBlending::Linear}},
           "compositing space: srgb as SVG, librsvg and browsers; linear light (gamma-correct)",
           "srgb");
  cmd->add_option("--background", c.background,
                  "background colour, e.g. white or #rrggbb (default: transparent)");
  cmd->add_flag("--stats", c.stats, "print counts and timings");
  add_memory_option(*cmd, c.limits);
  return cmd;
}

int run_draw(const DrawCommand& c) {
  DrawOptions o;
  o.width = c.width, o.height = c.height;
  o.antialias = !c.aliased;
  o.blending = c.blending;
  o.background = c.background;
  o.max_memory_bytes = c.limits.max_memory_bytes;
  // A colour value, never markup: anything else is a usage error before the drawing is read.
  if (!c.background.empty() && !is_svg_color(c.background)) {
    std::fprintf(stderr,
                 "candela: --background: cannot read colour '%s' (#rgb, #rrggbb, rgb(r, g, b) "
                 "or a colour name)\n",
                 c.background.c_str());
    return 2;
  }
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
