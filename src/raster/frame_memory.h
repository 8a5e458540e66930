// Buffers the pipeline reuses from one frame to the next: transformed vertices, set-up
// triangles, tile bins and per-tile counters. Keeping one FrameMemory across frames (an
// animation, many views, a benchmark) avoids reallocating and re-faulting them every frame.
#pragma once
#include <vector>

#include "raster/fragment/output.h"
#include "raster/geometry/vertex_transform.h"
#include "raster/rasterize/bin.h"
#include "raster/rasterize/scanline.h"
#include "raster/rasterize/triangle_setup.h"

namespace candela::raster {

struct FrameMemory {
  TransformedVertices vertices;
  std::vector<TriangleSetup> setups;
  std::vector<float> depth_keys;           // painter's algorithm
  std::vector<TriangleSetup> transparent;  // alpha-blended triangles, drawn last
  std::vector<float> transparent_keys;
  Bins bins;
  std::vector<FragmentCounters> tile_counters;
  std::vector<Span> spans;
};

}  // namespace candela::raster
