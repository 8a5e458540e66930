// The mip chain of a texture (texture.h): 2x2 box filtering level by level, as OpenGL's
// glGenerateMipmap is usually implemented (GL 4.6 section 8.14.4 leaves the filter open).
#include "scene/texture.h"

#include <algorithm>

namespace candela::scene {

void build_mipmaps(Texture& tex) {
  if (tex.levels.empty()) return;
  tex.levels.resize(1);
  if (!level_ok(tex.levels[0])) return;
  while (tex.levels.back().width > 1 || tex.levels.back().height > 1) {
    const MipLevel& src = tex.levels.back();
    MipLevel dst;
    dst.width = std::max(1, src.width / 2);
    dst.height = std::max(1, src.height / 2);
    dst.texels.resize(static_cast<size_t>(dst.width) * static_cast<size_t>(dst.height));
    for (int j = 0; j < dst.height; ++j) {
      // Source rows of this output row: 2j and 2j+1 (one row when the source has one), plus the
      // odd last row on the last output row.
      const int y0 = src.height == 1 ? 0 : 2 * j;
      const int y1 = src.height == 1 ? 0 : (j == dst.height - 1 ? src.height - 1 : 2 * j + 1);
      for (int i = 0; i < dst.width; ++i) {
        const int x0 = src.width == 1 ? 0 : 2 * i;
        const int x1 = src.width == 1 ? 0 : (i == dst.width - 1 ? src.width - 1 : 2 * i + 1);
        Texel sum{0, 0, 0, 0};
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) {
            const Texel& t = src.texels[size_t(y) * size_t(src.width) + size_t(x)];
            sum.r += t.r, sum.g += t.g, sum.b += t.b, sum.a += t.a;
          }
        const float n = static_cast<float>((y1 - y0 + 1) * (x1 - x0 + 1));
        dst.texels[static_cast<size_t>(j) * static_cast<size_t>(dst.width) +
                   static_cast<size_t>(i)] = {sum.r / n, sum.g / n, sum.b / n, sum.a / n};
      }
    }
    tex.levels.push_back(std::move(dst));
  }
}

}  // namespace candela::scene
