// `candela draw DRAWING.svg -o OUT.png`: rasterize an SVG drawing (the subset
// of docs/svg.md) through candela::draw_svg at its own size or any other. Exit
// status: 0 success, 1 bad input (the message names the file and the problem),
// 2 usage, as the other subcommands.
#pragma once
#include <candela/drawing.h>
#include <candela/limits.h>

#include <CLI/CLI.hpp>
#include <string>

namespace candela::app {

struct DrawCommand {
  std::string input;
  std::string output = "out.png";
  int width = 0,
      height = 0;        // one given: the other follows the drawing's aspect ratio
  bool aliased = false;  // the scanline fill instead of area coverage
  DrawBlending blending = DrawBlending::Srgb;
  std::string background;  // a colour (SVG syntax); empty: transparent
  bool stats = false;
  LoadLimits limits;  // --max-memory
};

// Adds the `draw` subcommand bound to c and returns it (the caller checks
// ->parsed()).
CLI::App* add_draw_command(CLI::App& app, DrawCommand& c);
int run_draw(const DrawCommand& c);

}  // namespace candela::app
