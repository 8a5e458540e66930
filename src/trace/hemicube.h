// Form factors by the hemicube (Cohen and Greenberg 1985, "The hemi-cube: a radiosity solution
// for complex environments"). In: the patches (radiosity_patches.h) turned once into a raster
// scene, and one shooting patch. Out: F[j], the form factor from the shooter to every patch j,
// the sum of the delta form factors of the hemicube pixels that see j. The five faces (top and
// four half sides) are 90° perspective views from the shooter's centre drawn by candela's own
// rasterizer (raster::render); which patch a pixel sees is encoded in its colour.
// Encoding: all patches form ONE mesh (one node) with unshared vertices and an Unlit material,
// each patch's three vertex colours holding its index + 1 as small integers (r = id mod 4096,
// g = id / 4096; 2^24 ids). Every vertex of a triangle has the same colour, so interpolation
// returns it to within float rounding (relative 1e-7 of <= 4095), and rounding recovers the id
// exactly; no anti-aliasing, no lighting, no clamping touch it. One node instead of one node
// per patch (the object-id AOV way) removes the per-instance cost: ~10x faster per face.
// Delta form factors for a face pixel at (x, y) on the plane at distance 1 (pixel area dA):
// top face dA / (pi (x^2 + y^2 + 1)^2), side faces z dA / (pi (y^2 + z^2 + 1)^2) with z the
// height above the shooter's plane; the table is normalised to sum to exactly 1.
#pragma once
#include <cstdint>
#include <vector>

#include "core/result.h"
#include "raster/frame_memory.h"
#include "raster/framebuffer.h"
#include "scene/scene.h"
#include "trace/radiosity_patches.h"

namespace candela::trace {

// The patches as a raster scene (one mesh, ids in the vertex colours), plus the depth range the faces use.
struct HemicubeScene {
  scene::Scene scene;
  float near = 1e-4f, far = 10;
};
HemicubeScene make_hemicube_scene(const PatchMesh& patches);
// The colour encoding above: patch k <-> colour; decode gives k + 1, 0 for background or a
// colour that is not an exact id.
Color encode_patch_id(uint32_t k);
uint32_t decode_patch_id(float r, float g);

// A hemicube of res x res pixels per full face (res even), reused from shot to shot.
struct Hemicube {
  int res = 0;
  int threads = 0;  // rasterizer threads (0: all cores)
  std::vector<float> top, side;  // delta form factors, row-major, side rows y >= res/2 only
  raster::Framebuffer fb;
  raster::FrameMemory memory;
  size_t renders = 0;  // faces drawn so far
};
Result<Hemicube> make_hemicube(int res, int threads);

// hs.scene's camera is set per face and restored. F (resized to the patch count and overwritten) from patch `shooter`. Pixels that see nothing,
// or the back of a patch, contribute nothing. Returns the sum of F (<= 1).
Result<double> hemicube_form_factors(HemicubeScene& hs, const PatchMesh& patches, uint32_t shooter,
                                     Hemicube& cube, std::vector<float>& F);

}  // namespace candela::trace
