// Stages 2-6a for one chunk of a draw's triangles, the unit of the parallel geometry stage:
// index and finiteness checks, trivial reject by outcodes, the flat face colour, culling
// (cull.h), clipping of triangles that cross a plane (clip.h, fanned back into triangles), divide
// and viewport (viewport.h), setup (triangle_setup.h) and binning (bin.h).
// In: the draw's transformed vertices and a range of its triangles. Out: a GeometryChunk with
// the set-up triangles in submission order, binned; triangles that wait to be sorted (all of
// them under the painter's algorithm, blended ones otherwise) apart, with their sort keys; and
// the stage counters; with a debug pixel, the chunk's triangles covering it. A chunk depends only
// on its own range, so chunks run on any thread in any order and the frame is the same.
#pragma once
#include <span>
#include <vector>

#include "raster/draw_state.h"
#include "raster/geometry/cull.h"
#include "raster/geometry/vertex_transform.h"
#include "raster/pipeline.h"
#include "raster/rasterize/bin.h"

namespace candela::raster {

// Triangles per chunk: a fixed number (never the thread count), so the chunks and therefore the
// picture are the same however many threads run them.
constexpr size_t kChunkTriangles = 2048;

struct GeometryChunk {
  std::vector<TriangleSetup> setups;  // binned, in submission order
  TileBins bins;
  std::vector<TriangleSetup> deferred;     // to be sorted back to front before binning
  std::vector<float> deferred_keys;        // their depth keys (sum of the corners' window z)
  RasterStats stats;                       // the geometry counters of this chunk only
  std::vector<CoveringTriangle> covering;  // set-up triangles covering the debug pixel, in order
};

struct AssemblyInput {
  const scene::Mesh& mesh;
  const TransformedVertices& tv;
  const DrawState& draw;
  uint32_t draw_index = 0;
  std::span<const shading::ShadingLight> lights;
  Color ambient;
  Viewport viewport;
  int tiles_x = 0, tiles_y = 0;
  CullMode cull = CullMode::Back;
  FrontFace front_face = FrontFace::CounterClockwise;
  bool painter = false;               // everything deferred (sorted), nothing binned here
  bool exact_depth = false;           // the depth or distance AOV: keep each triangle's view plane
  int margin = 0;                     // bounding-box margin in pixels (1 for multisampling)
  const DebugPixel* debug = nullptr;  // when set, the pixel whose covering triangles are listed
  UserClipPlanes user_planes{};       // the draw's additional clip planes (clip space)
};

// Triangles [first, last) (indices of triangles, not of the index buffer) into out, which is
// cleared first (its memory kept).
void assemble_chunk(const AssemblyInput& in, size_t first, size_t last, GeometryChunk& out);

}  // namespace candela::raster
