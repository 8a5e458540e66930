// The reference hemicube: the first way candela drew form factors, kept as the twin the fast
// item-buffer hemicube (hemicube.h) is tested against. In: the patches turned once into a
// raster scene, one shooter, a light::Hemicube (its weight tables and depth range). Out: F as
// light::hemicube_form_factors gives it. Each of the five faces is a full raster::render of the
// whole face (scene flatten, vertex shading, clear, every pixel of the side faces) and a pixel's
// patch is read back from its colour.
// Encoding: all patches form ONE mesh (one node) with unshared vertices and an Unlit material,
// each patch's three vertex colours holding its index + 1 as small integers (r = id mod 4096,
// g = id / 4096; 2^24 ids). Every vertex of a triangle has the same colour, so interpolation
// returns it to within float rounding (relative 1e-7 of <= 4095), and rounding recovers the id
// exactly; no anti-aliasing, no lighting, no clamping touch it.
#pragma once
#include <cstdint>
#include <vector>

#include "core/result.h"
#include "light/hemicube.h"
#include "scene/scene.h"

namespace candela::test {

scene::Scene make_hemicube_scene(const light::PatchMesh& patches);
// patch k <-> colour; decode gives k + 1, 0 for background or a colour that is not an exact id.
Color encode_patch_id(uint32_t k);
uint32_t decode_patch_id(float r, float g);

// hs's camera is set per face and restored. Errors: a rasterizer failure.
Result<double> hemicube_form_factors_full_render(scene::Scene& hs, const light::PatchMesh& patches,
                                                 uint32_t shooter, const light::Hemicube& cube,
                                                 int threads, std::vector<float>& F);

}  // namespace candela::test
