// Image-space edges: a post-process over the depth and normal buffers (Saito and Takahashi
// 1990's G-buffer lines). In: the framebuffer's window depth (the z-buffer, 1 on background),
// the projection's depth row, and view-space normals (the normal AOV, when present). Out: a
// mask over the framebuffer's slots, 1 on edge pixels.
//   depth:  the inverse view depth u = 1/w (perspective; the view depth itself when
//           orthographic) is affine in screen space over any plane, and so is window depth, from
//           which it is recovered exactly: z_ndc = -P22 + P23 u. So its second difference along a
//           row, a column or a diagonal, |u(a) - 2 u(c) + u(b)|, is zero on every plane however
//           tilted (a first-derivative Sobel on depth would mark a tilted floor) and large at a
//           step. Pixel c is a depth edge when that difference exceeds depth_threshold * u(c) in
//           any of the four directions; background is u = 0, so a surface's outline toward the
//           background is found too.
//   normal: the Roberts cross on the normals: c is a normal edge when the normals of
//           either diagonal pair of the 2x2 cell at c differ by more than the crease angle.
// Only surface pixels (depth > 0) are marked; pixels at the image border compare with what
// exists. Bit-identical for any thread count (a pure function of the buffers).
#pragma once
#include <cstdint>
#include <vector>

#include "raster/framebuffer.h"

namespace candela::raster::npr {

// The projection's depth row (clip_from_view): z_clip = p22 z_view + p23, w = -z_view in
// perspective, 1 in orthographic projection.
struct DepthRow {
  bool orthographic = false;
  float p22 = -1, p23 = 0;
};

// The quantity affine over planes at window depth z_win (< 1): 1/w, or the view depth.
inline float planar_depth(const DepthRow& row, float z_win) {
  const float z_ndc = 2 * z_win - 1;
  return row.orthographic ? (row.p23 - z_ndc) / row.p22 : (z_ndc + row.p22) / row.p23;
}

std::vector<uint8_t> detect_image_edges(const Framebuffer& fb, const DepthRow& row,
                                        float depth_threshold, float crease_angle_deg);

// Colours the marked pixels; returns how many.
size_t paint_mask(Framebuffer& fb, const std::vector<uint8_t>& mask, Color color);

}  // namespace candela::raster::npr
