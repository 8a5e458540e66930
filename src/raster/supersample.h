// Supersampling (SSAA): the whole pipeline at k times the resolution in each direction, then a
// k x k box filter down to the output; every sample is shaded, unlike MSAA. The output's depth
// and AOVs come from a pass at the output resolution, so labels stay exact (never averaged).
// In: scene, settings, k (2..4), the output framebuffer. Out: the stats of the supersampled pass.
#pragma once
#include "raster/pipeline.h"

namespace candela::raster {

Result<RasterStats> render_supersampled(const scene::Scene& scene, const RasterSettings& settings,
                                        int k, Framebuffer& fb, FrameMemory* memory = nullptr);

}  // namespace candela::raster
