// `candela draw DRAWING.svg -o OUT.png`: rasterize an SVG drawing (the subset of docs/svg.md)
// with draw2d at its own size or any other. Exit status: 0 success, 1 bad input (the message
// names the file and the problem), as the other subcommands.
#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "core/limits.h"

namespace candela::app {

struct DrawOptions {
  std::string input;
  std::string output = "out.png";
  std::optional<int> width, height;  // one given: the other follows the drawing's aspect ratio
  bool aliased = false;              // the scanline fill instead of area coverage
  std::string background;            // a colour (SVG syntax); empty: transparent
  bool stats = false;
  Limits limits;  // --max-memory
};

// Adds the `draw` subcommand bound to o and returns it (the caller checks ->parsed()).
CLI::App* add_draw_command(CLI::App& app, DrawOptions& o);
int run_draw(const DrawOptions& o);

}  // namespace candela::app
