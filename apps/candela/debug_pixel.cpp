// --debug-pixel (see debug_pixel.h).
#include "debug_pixel.h"

#include <cstdio>

namespace candela::app {

int run_debug_pixel(const Scene& scene, const RenderOptions& options, const std::string& xy) {
  int x = 0, y = 0;
  char tail = 0;
  if (std::sscanf(xy.c_str(), "%d,%d%c", &x, &y, &tail) != 2) {
    std::fprintf(stderr, "candela: --debug-pixel: expected x,y (two whole numbers), got \"%s\"\n",
                 xy.c_str());
    return 2;
  }
  try {
    std::fputs(debug_pixel(scene, options, x, y).c_str(), stdout);
  } catch (const Exception& e) {
    std::fprintf(stderr, "candela: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace candela::app
