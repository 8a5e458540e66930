// SSAA by rendering big and box-filtering: each output pixel averages its k x k samples. Without
// AOVs the depth image takes one sample per pixel (the one nearest the centre), unfiltered.
#include "raster/supersample.h"

namespace candela::raster {

Result<RasterStats> render_supersampled(const scene::Scene& scene, const RasterSettings& settings,
                                        int k, Framebuffer& fb, FrameMemory* memory) {
  if (k < 1 || k > 4) return Error{"", 0, "supersampling takes 1 to 4 samples per axis"};
  if (k == 1) return render(scene, settings, fb, memory);
  auto big = make_framebuffer(fb.width * k, fb.height * k);
  if (!big) return big.error();
  auto stats = render(scene, settings, *big, memory);
  if (!stats) return stats;
  if (fb.aov.enabled || !fb.overdraw.empty()) {
    if (auto labels = render(scene, settings, fb, memory); !labels) return labels;
  }
  const float inv = 1.0f / static_cast<float>(k * k);
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) {
      float r = 0, g = 0, b = 0;
      for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) {
          const size_t s = big->index(x * k + i, y * k + j);
          r += big->r[s], g += big->g[s], b += big->b[s];
        }
      const size_t d = fb.index(x, y);
      fb.r[d] = r * inv, fb.g[d] = g * inv, fb.b[d] = b * inv;
      if (!fb.aov.enabled) fb.depth[d] = big->depth[big->index(x * k + k / 2, y * k + k / 2)];
    }
  return stats;
}

}  // namespace candela::raster
