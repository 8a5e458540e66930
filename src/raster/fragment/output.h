// Stages 7-10 for the pixels one rasterizer found covered: depth test, interpolation, shading
// and the write into the framebuffer. Both rasterizers call the same per-pixel code, so they
// give identical pictures whenever they give identical coverage.
// In: a TriangleSetup, its DrawState and covered pixels (4x4 block masks or spans).
// Out: colour, depth (and overdraw counts) written; counters incremented.
#pragma once
#include <span>

#include "raster/draw_state.h"
#include "raster/framebuffer.h"
#include "raster/pipeline.h"
#include "raster/rasterize/multisample.h"
#include "raster/rasterize/scan.h"
#include "raster/rasterize/scanline.h"
#include "scene/camera.h"
#include "shading/phong.h"

namespace candela::raster {

struct FragmentContext {
  Framebuffer* fb = nullptr;
  std::span<const DrawState> draws;
  std::span<const shading::ShadingLight> lights;
  Color ambient;
  DepthFunc depth_func = DepthFunc::Less;
  bool depth_write = true;
  Mat4 world_from_view;  // for world-space normals in the AOVs
  // Pixel rays in view space for exact AOV depths and distances (scene::view_ray: the ray
  // tracers' camera rays, so both agree for any principal point, skew or window).
  scene::ViewRays view_rays;
};

struct FragmentCounters {
  size_t covered = 0, depth_failed = 0, discarded = 0, shaded = 0;
  FragmentCounters& operator+=(const FragmentCounters& o) {
    covered += o.covered, depth_failed += o.depth_failed, discarded += o.discarded,
        shaded += o.shaded;
    return *this;
  }
};

void draw_blocks(const FragmentContext& ctx, const TriangleSetup& t, const BlockMask* blocks,
                 int count, FragmentCounters& counters);
// Multisampled: shades once per pixel (at its centre), tests and writes depth and colour per
// covered sample; the pixel centre's own coverage and depth drive the (non-anti-aliased) AOVs.
void draw_sample_masks(const FragmentContext& ctx, const TriangleSetup& t, const SampleMask* pixels,
                       int count, FragmentCounters& counters);
void draw_spans(const FragmentContext& ctx, const TriangleSetup& t, std::span<const Span> spans,
                FragmentCounters& counters);

}  // namespace candela::raster
