// `candela render --debug-pixel x,y`: candela::debug_pixel's story of one pixel
// on stdout.
#pragma once
#include <candela/candela.h>

#include <string>

namespace candela::app {

// xy is "x,y" (column, row from the top). Returns the exit status: 0, 1 (a
// pixel outside the image, a render error), 2 (not two whole numbers).
int run_debug_pixel(const Scene& scene, const RenderOptions& options, const std::string& xy);

}  // namespace candela::app
