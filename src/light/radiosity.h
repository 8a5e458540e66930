// Progressive-refinement radiosity (Cohen, Chen, Wallace and Greenberg 1988, "A progressive
// refinement approach to fast radiosity image generation"), with hemicube form factors (Cohen
// and Greenberg 1985; light/hemicube.h) on uniformly subdivided patches (trace/
// radiosity_patches.h). In: a Scene (diffuse reflectance = material.color, emitted radiance =
// material.emissive; specular, mirror and glass lobes, textures and point/spot/directional
// lights are ignored: radiosity is diffuse only) and RadiositySettings. Out: a view-independent
// RadiositySolution, one world-space mesh per surface with the radiance interpolated to its
// vertices (area-weighted mean of the patches around each vertex), drawn from any camera by the
// rasterizer with Gouraud-interpolated vertex colours (Unlit material, mesh.colors).
// Units: everything is radiance (radiosity / pi), so the solution compares directly with the
// path tracer. Each step shoots the patch with the most unshot power (luminance x area):
//   dB_j = rho_j dB_i F_ij A_i / A_j,
// until the unshot power is at most threshold x the emitted power (default 1%: the solution is
// then missing at most 1% of the power it will ever hold; or max_shots). The 1988 paper's
// ambient term is not offered: it spreads the unshot power uniformly over the area of a closed
// environment, so in an open one (the Cornell box) it over-brightened dark faces by up to
// +114%; stopping on the stated energy error replaces it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/progress.h"
#include "core/result.h"
#include "scene/scene.h"
#include "trace/render.h"

namespace candela::light {

struct RadiositySettings {
  float max_patch_area = 0.0005f;  // world units^2; 4360 patches on the Cornell box (metres)
  int hemicube_res = 128;          // pixels along a full hemicube face
  float threshold = 0.01f;         // stop when unshot power <= threshold x emitted power
  size_t max_shots = 0;            // 0: 50 x the patch count
  int threads = 0;                 // threads for the hemicube faces (0: all cores)
  Progress* progress = nullptr;    // told how far the solve is (shots, unshot power); can cancel
};

struct RadiosityStats {
  size_t patches = 0, surfaces = 0, vertices = 0;
  size_t shots = 0;
  int hemicube_res = 0;
  size_t hemicube_renders = 0;    // faces drawn: 5 per shot (one full top, four half sides)
  size_t hemicube_fragments = 0;  // pixel centres covered on those faces
  // ms_solve = ms_form_factors (item buffers + summing F) + ms_shoot (choosing the shooter,
  // distributing its power).
  double ms_subdivide = 0, ms_solve = 0, ms_form_factors = 0, ms_shoot = 0;
  double emitted_power = 0;  // sum of luminance(emission) x area
  double unshot_power = 0;   // what is left when the solve stops
  // The stated energy error of the solution: the power not yet distributed (it would only add
  // light), as a fraction of the emitted power.
  double unshot_fraction() const { return emitted_power > 0 ? unshot_power / emitted_power : 0; }
};

// The saved form (io/radiosity_file.h): one mesh per surface, world space, positions,
// normals, indices and colors = radiance per vertex.
struct RadiositySolution {
  std::vector<scene::Mesh> surfaces;
};

// Per-patch results, for tests: radiance B_i and area A_i.
struct RadiosityPatchResult {
  std::vector<Color> radiance;
  std::vector<float> area;
  std::vector<Color> emission;
};

// Errors: a bad patch area or hemicube size, too many patches, a rasterizer failure.
Result<RadiositySolution> solve_radiosity(const scene::Scene& scene,
                                          const RadiositySettings& settings,
                                          RadiosityStats* stats = nullptr,
                                          RadiosityPatchResult* patches = nullptr);

// Draws the solution from scene's camera (its background for empty pixels) at width x height
// into image (linear radiance). Errors: a bad camera or size.
Status draw_radiosity(const RadiositySolution& solution, const scene::Scene& scene, int width,
                      int height, int threads, trace::TraceImage& image, double* ms = nullptr);

}  // namespace candela::light
