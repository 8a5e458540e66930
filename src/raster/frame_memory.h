// Buffers the pipeline reuses from one frame to the next: transformed vertices, the geometry
// chunks (set-up and binned triangles), the frame's sorted triangles, per-tile counters and
// depth bounds. Keeping one FrameMemory across frames (an animation, many views, a benchmark)
// avoids reallocating and re-faulting them every frame.
#pragma once
#include <vector>

#include "raster/fragment/hierarchical_depth.h"
#include "raster/fragment/output.h"
#include "raster/geometry/assemble.h"
#include "raster/geometry/vertex_transform.h"
#include "raster/rasterize/scanline.h"

namespace candela::raster {

struct FrameMemory {
  TransformedVertices vertices;
  std::vector<GeometryChunk> chunks;  // the chunks waiting for the tiles
  GeometryChunk sorted;               // painter's algorithm: every triangle; else the blended ones
  std::vector<FragmentCounters> tile_counters;
  std::vector<TileDepthBound> tile_depth;
  std::vector<uint8_t> tile_cleared;
  std::vector<Span> spans;
};

}  // namespace candela::raster
