// Binning by bounding box into 64x64 tiles: a counting sort, count per tile, prefix sums, then
// every triangle's index written into the ranges of its tiles in triangle order.
#include "raster/rasterize/bin.h"

#include "raster/rasterize/scan.h"

namespace candela::raster {

size_t bin_triangles(std::span<const TriangleSetup> setups, int tiles_x, int tiles_y,
                     TileBins& bins) {
  const size_t tiles = size_t(tiles_x) * size_t(tiles_y);
  bins.tiles_x = tiles_x, bins.tiles_y = tiles_y;
  bins.start.assign(tiles + 1, 0);
  const auto each_tile = [&](const TriangleSetup& t, auto&& f) {
    const int tx0 = t.min_x / kTileSize, tx1 = t.max_x / kTileSize;
    const int ty0 = t.min_y / kTileSize, ty1 = t.max_y / kTileSize;
    for (int ty = ty0; ty <= ty1; ++ty)
      for (int tx = tx0; tx <= tx1; ++tx) f(size_t(ty) * size_t(tiles_x) + size_t(tx));
  };
  for (const TriangleSetup& t : setups) each_tile(t, [&](size_t tile) { ++bins.start[tile + 1]; });
  for (size_t t = 0; t < tiles; ++t) bins.start[t + 1] += bins.start[t];
  bins.entries.resize(bins.start[tiles]);
  // Write cursors: start[t] moves to start[t + 1] while filling, then is restored.
  for (size_t i = 0; i < setups.size(); ++i)
    each_tile(setups[i], [&](size_t tile) { bins.entries[bins.start[tile]++] = uint32_t(i); });
  for (size_t t = tiles; t > 0; --t) bins.start[t] = bins.start[t - 1];
  bins.start[0] = 0;
  return bins.entries.size();
}

}  // namespace candela::raster
