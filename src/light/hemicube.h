// Form factors by the hemicube (Cohen and Greenberg 1985, "The hemi-cube: a radiosity solution
// for complex environments"). In: the patches (radiosity_patches.h) and one shooting patch.
// Out: F[j], the form factor from the shooter to every patch j, the sum of the delta form
// factors of the hemicube pixels that see j.
// The five faces are 90° perspective views from the shooter's centre, drawn by candela's own
// rasterizer stages as item buffers (raster/item_buffer.h: clip, viewport, setup, scan, depth
// less; patch index + 1 per pixel, no shading, no AOVs, no scene flattening):
// - once per shot every welded vertex goes into the shooter's frame (u, v, n); a face's clip
//   coordinates are then a signed permutation of those plus the projection, and each face gets
//   the list of patches not wholly outside one of its frustum planes (tested in the frame);
// - the top face is res x res; each side face only its upper half, res x res/2, through an
//   off-centre (asymmetric) frustum whose bottom plane is the shooter's plane: the lower half
//   never counts, so it is never drawn. Its pixel centres are those of a full face's upper half;
// - the faces are independent buffers drawn in parallel, then summed into F in a fixed order
//   (top, +u, -u, +v, -v; rows bottom up), so F is bit-identical for any thread count.
// Delta form factors for a face pixel at (x, y) on the plane at distance 1 (pixel area dA):
// top face dA / (pi (x^2 + y^2 + 1)^2), side faces z dA / (pi (y^2 + z^2 + 1)^2) with z the
// height above the shooter's plane; the table is normalised to sum to exactly 1.
// hemicube_reference.h keeps the earlier way (five full raster::render calls) to test against.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "core/result.h"
#include "light/radiosity_patches.h"
#include "parallel/parallel_for.h"
#include "raster/item_buffer.h"

namespace candela::light {

// Near and far planes of the faces, from the patches' bounding box (near = 1e-3 x diagonal, far
// = 2 x diagonal); the eye sits half the near distance above the shooter's centre.
struct HemicubeDepth {
  float near = 1e-4f, far = 10;
};
HemicubeDepth hemicube_depth(const PatchMesh& patches);

constexpr int kHemicubeFaces = 5;

// A hemicube of res x res pixels per full face (res even), reused from shot to shot.
struct Hemicube {
  int res = 0;
  HemicubeDepth depth;
  std::vector<float> top;  // delta form factors, res x res, row-major, row 0 at the bottom
  std::vector<float>
      side;  // res x res/2: the upper half of a side face, row 0 at the shooter's plane
  raster::ItemBuffer faces[kHemicubeFaces];
  std::vector<Vec3> vertices;           // the welded vertices of all surfaces, world space
  std::vector<uint32_t> corner_vertex;  // 3 per patch: its corners in `vertices`
  std::vector<Vec3> frame;              // per shot: vertices in the shooter's frame (u, v, n)
  std::vector<uint32_t> outcodes;       // per shot: per vertex, the frustum planes it is outside
  std::vector<uint32_t> lists[kHemicubeFaces];  // per shot: the patches each face may see
  std::vector<uint32_t> seen;                   // per shot: the patches some pixel sees
  std::unique_ptr<parallel::Executor> executor;
  size_t renders = 0;    // faces drawn so far
  size_t fragments = 0;  // pixel centres covered so far, all faces
};
// threads: for the faces (0: all cores). Errors: res odd or outside [2, 4096].
Result<Hemicube> make_hemicube(int res, int threads, const PatchMesh& patches);

// F (resized to the patch count and overwritten) from patch `shooter`. Pixels that see nothing,
// or the back of a patch, contribute nothing. Returns the sum of F (<= 1).
double hemicube_form_factors(const PatchMesh& patches, uint32_t shooter, Hemicube& cube,
                             std::vector<float>& F);

}  // namespace candela::light
