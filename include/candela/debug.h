// debug_pixel: one pixel replayed through a renderer, described stage by stage or bounce by
// bounce, for `candela render --debug-pixel x,y`. Pixel (x, y) is column x, row y from the top
// (as in a Frame and OpenCV). The rasterizer: every triangle whose coverage includes the pixel
// centre, in submission order, with its depth there and what the depth test made of it, then
// the surface kept and the pixel's colour and AOVs. Whitted: the tree of rays of each sample
// (camera, reflection, refraction, behind blended surfaces) with what each hit and saw. Path
// and photon: the vertices of the first samples' paths (emission, light sampled, the next
// direction, why the path ended) and the pixel's mean. Radiosity: the surface seen and the
// solution's radiance there. The values are the renderer's own (the same code paths and
// samples as render()), so the story adds up to the pixel the frame shows.
#pragma once
#include <candela/export.h>
#include <candela/render.h>
#include <candela/scene.h>

#include <string>

namespace candela {

CANDELA_API std::string debug_pixel(const Scene& scene, const RenderOptions& options, int x, int y);

}  // namespace candela
