// Fuzz target: the SVG subset (io/svg.h, parse_svg) and its rendering (draw2d::render_drawing)
// at 64 x 48, anti-aliased and aliased by the input's first byte: values, styles, transforms,
// path data, arcs, flattening, clipping, coverage and scanline fills, strokes.
#include <string>

#include "draw2d/render_drawing.h"
#include "fuzz_util.h"
#include "io/svg.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace candela;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Budget budget(fuzz::fuzz_limits());
  io::SvgLoadStats stats;
  auto drawing = io::parse_svg(text, "fuzz.svg", &stats, &budget);
  if (!drawing) return 0;
  draw2d::DrawingRenderOptions options;
  options.antialias = size == 0 || (data[0] & 1) == 0;
  options.max_memory_bytes = fuzz::fuzz_limits().max_memory_bytes;
  (void)draw2d::render_drawing(*drawing, 64, 48, options);
  return 0;
}
