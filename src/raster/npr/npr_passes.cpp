// The non-photorealistic passes (see npr_passes.h).
#include "raster/npr/npr_passes.h"

#include "core/timer.h"
#include "raster/npr/feature_lines.h"
#include "raster/npr/hatching.h"
#include "raster/npr/image_edges.h"

namespace candela::raster {

// Image-space edges read the view normals: when the caller did not ask for them, they are
// added for the frame and dropped after (the returned bits say so).
uint32_t add_edge_planes(Framebuffer& fb) {
  const uint32_t missing = kAovNormalView & ~fb.aov.enabled;
  const size_t n = fb.depth.size();
  if (missing & kAovNormalView)
    for (std::vector<float>& c : fb.aov.normal_view) c.assign(n, 0.0f);
  fb.aov.enabled |= missing;
  return missing;
}

void drop_planes(Framebuffer& fb, uint32_t added) {
  if (added & kAovNormalView)
    for (std::vector<float>& c : fb.aov.normal_view) std::vector<float>().swap(c);
  fb.aov.enabled &= ~added;
}

// The non-photorealistic passes after the surfaces, in their order: hatching replaces the
// shaded tones, then edges and lines are drawn over it.
void npr_passes(const scene::Scene& scene, const scene::CameraMatrices& cam, bool ortho,
                const RasterSettings& settings, const Mat4& planes_eye_from_world, Framebuffer& fb,
                RasterStats& stats) {
  const npr::NprSettings& n = settings.npr;
  Stopwatch sw;
  if (n.hatching)
    stats.npr_hatched_pixels = apply_hatching(npr::make_tonal_art_map(), fb, n.hatch_scale);
  if (n.image_edges)
    stats.npr_image_edge_pixels = npr::paint_mask(
        fb,
        npr::detect_image_edges(fb, {ortho, cam.clip_from_view.m[2][2], cam.clip_from_view.m[2][3]},
                                n.depth_threshold, n.crease_angle_deg),
        n.line_color);
  if (n.lines) {
    const npr::FeatureLineStats l = npr::draw_feature_lines(
        scene, cam, ortho, settings.front_face, n, settings.line_clip, fb, &planes_eye_from_world);
    stats.npr_silhouettes = l.silhouettes, stats.npr_creases = l.creases;
    stats.npr_boundaries = l.boundaries, stats.npr_line_pixels = l.pixels;
  }
  stats.ms_npr = sw.milliseconds();
}

}  // namespace candela::raster
