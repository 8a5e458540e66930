// The rasterizer's options of `candela render` (render_command.h).
#include "cli_options.h"
#include "render_command.h"

namespace candela::app {

void add_raster_options(CLI::App& r, RenderOptions& o) {
  RasterOptions& ro = o.raster;
  add_enum<std::optional<Shading>>(r, "--shading", ro.shading,
                                   {{"flat", Shading::Flat},
                                    {"gouraud", Shading::Gouraud},
                                    {"phong", Shading::Phong},
                                    {"unlit", Shading::Unlit}},
                                   "raster: override every material's shading");
  add_enum(r, "--cull", ro.cull,
           {{"back", Cull::Back}, {"front", Cull::Front}, {"none", Cull::None}},
           "raster: face culling", "back");
  add_enum(r, "--front-face", ro.front_face,
           {{"ccw", FrontFace::CounterClockwise}, {"cw", FrontFace::Clockwise}},
           "raster: winding of front faces", "ccw");
  add_enum(r, "--rasterizer", ro.rasterizer,
           {{"tiled", Rasterizer::Tiled}, {"scanline", Rasterizer::Scanline}},
           "raster: tiled (parallel) or scanline (the reference)", "tiled");
  add_enum(r, "--depth-func", ro.depth_func,
           {{"less", DepthFunc::Less},
            {"lequal", DepthFunc::LessEqual},
            {"greater", DepthFunc::Greater},
            {"gequal", DepthFunc::GreaterEqual},
            {"equal", DepthFunc::Equal},
            {"always", DepthFunc::Always}},
           "raster: depth test", "less");
  add_enum(r, "--hidden-surface", ro.hidden_surface,
           {{"zbuffer", HiddenSurface::ZBuffer}, {"painter", HiddenSurface::Painter}},
           "raster: z-buffer, or the painter's algorithm (sort, no z-buffer)", "zbuffer");
  add_enum(r, "--aa", o.antialias,
           {{"none", Antialias::None},
            {"msaa2", Antialias::Msaa2},
            {"msaa4", Antialias::Msaa4},
            {"msaa8", Antialias::Msaa8},
            {"ssaa2", Antialias::Ssaa2},
            {"ssaa3", Antialias::Ssaa3},
            {"ssaa4", Antialias::Ssaa4}},
           "raster: anti-aliasing (the ray tracers take --spp)", "none");
  r.add_flag_callback(
      "--wireframe", [&ro] { ro.edges = Edges::Wireframe; },
      "raster: draw every triangle edge as a 3D line instead of the surfaces");
  r.add_flag_callback(
      "--edges", [&ro] { ro.edges = Edges::Overlay; },
      "raster: draw the visible triangle edges over the shaded surfaces");
  add_enum(
      r, "--line-clip", ro.line_clip,
      {{"liang-barsky", LineClip::LiangBarsky}, {"cohen-sutherland", LineClip::CohenSutherland}},
      "raster: clipper of the --wireframe/--edges lines (homogeneous space)", "liang-barsky");
}

}  // namespace candela::app
