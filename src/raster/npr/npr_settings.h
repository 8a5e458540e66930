// The rasterizer's non-photorealistic passes (docs/npr.md), as RasterSettings carries them:
// toon shading for every material, object-space feature lines, image-space edges and
// hatching, with their parameters and the one check of their ranges.
#pragma once
#include "core/result.h"
#include "core/vec.h"

namespace candela::raster::npr {

constexpr int kMaxLineWidth = 16;  // pixels
constexpr int kMinToonBands = 2, kMaxToonBandsOption = 16;

struct NprSettings {
  // > 0: every material without a ToonModel of its own is toon-shaded with this many bands
  // (its Phong ka, kd, ks and shininess; a specular band where it has ks).
  int toon_bands = 0;
  bool lines = false;        // silhouette, crease and boundary edges of the meshes (object space)
  bool image_edges = false;  // depth and normal discontinuities of the picture (image space)
  bool hatching = false;     // tonal art maps replace the shaded tone by pencil strokes
  int line_width = 1;        // pixels, 1 .. kMaxLineWidth
  float crease_angle_deg = 60;  // (0, 180): creases in object space and normal edges in image space
  // Image space: an inverse-depth second difference above this fraction of the pixel's own
  // inverse depth is a depth edge (image_edges.h).
  float depth_threshold = 0.05f;
  float hatch_scale = 1;  // screen pixels per tonal-art-map texel, [0.25, 16]
  Color line_color{0, 0, 0};

  bool any() const { return toon_bands > 0 || lines || image_edges || hatching; }
};

// The settings' ranges, with a message naming the option and the range when one is out.
Status check(const NprSettings& s);

}  // namespace candela::raster::npr
