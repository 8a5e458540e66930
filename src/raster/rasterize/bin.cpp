// Binning by bounding box into 64x64 tiles.
#include "raster/rasterize/bin.h"

#include "raster/rasterize/scan.h"

namespace candela::raster {

void Bins::reset(int tx, int ty) {
  tiles_x = tx;
  tiles_y = ty;
  tile.resize(size_t(tx) * ty);
  clear();
}

void Bins::clear() {
  for (auto& b : tile) b.clear();
}

int bin_triangle(Bins& bins, const TriangleSetup& t, uint32_t index) {
  const int tx0 = t.min_x / kTileSize, tx1 = t.max_x / kTileSize;
  const int ty0 = t.min_y / kTileSize, ty1 = t.max_y / kTileSize;
  for (int ty = ty0; ty <= ty1; ++ty)
    for (int tx = tx0; tx <= tx1; ++tx) bins.tile[size_t(ty) * bins.tiles_x + tx].push_back(index);
  return (tx1 - tx0 + 1) * (ty1 - ty0 + 1);
}

}  // namespace candela::raster
