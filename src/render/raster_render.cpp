// The rasterizer behind render() (candela/render.h): options to RasterSettings, the framebuffer
// with the AOV planes asked for, MSAA or SSAA, and the tiled, bottom-up planes moved into the
// Frame's top-down arrays plane by plane (each released once copied, so a frame with every AOV
// peaks at the framebuffer plus one plane, not two copies of everything).
#include <algorithm>
#include <cmath>
#include <limits>

#include "raster/frame_memory.h"
#include "raster/supersample.h"
#include "render/errors.h"
#include "render/job.h"
#include "render/stats_report.h"

namespace candela::api {
namespace {

constexpr float kNoSurface = std::numeric_limits<float>::infinity();

// f(row, x0, n, slot): the n pixels from (x0, row) (row 0 at the top) lie at plane slots
// slot .. slot + n - 1. A run is one row of a 4x4 block (Framebuffer::index: blocks of 16
// consecutive slots, rows of 4).
template <class F>
void tile_runs(const raster::Framebuffer& fb, F&& f) {
  constexpr int kRun = 4;
  for (int y = 0; y < fb.height; ++y)
    for (int x0 = 0; x0 < fb.width; x0 += kRun)
      f(fb.height - 1 - y, x0, std::min(kRun, fb.width - x0), fb.index(x0, y));
}

// channels planes interleaved into out (allocated here, so that only one AOV exists twice at a
// time), then released.
template <class T, class U>
void take_planes(const raster::Framebuffer& fb, std::vector<T>* planes, int channels,
                 std::vector<U>& out, bool background_inf = false) {
  if (planes[0].empty()) return;
  const size_t c = size_t(channels), w = size_t(fb.width);
  out.resize(size_t(fb.width) * size_t(fb.height) * c);
  tile_runs(fb, [&](int row, int x0, int n, size_t slot) {
    U* dst = &out[(size_t(row) * w + size_t(x0)) * c];
    for (size_t k = 0; k < c; ++k) {
      const T* src = &planes[k][slot];
      for (int i = 0; i < n; ++i) {
        U v = static_cast<U>(src[i]);
        if constexpr (std::is_floating_point_v<U>)
          if (background_inf && v == 0) v = kNoSurface;
        dst[size_t(i) * c + k] = v;
      }
    }
  });
  for (int k = 0; k < channels; ++k) std::vector<T>().swap(planes[k]);
}

}  // namespace

raster::RasterSettings raster_settings(const Job& job) {
  const RasterOptions& o = job.options.raster;
  raster::RasterSettings s;
  s.threads = job.options.threads;
  s.cull = o.cull == Cull::Front  ? raster::CullMode::Front
           : o.cull == Cull::None ? raster::CullMode::None
                                  : raster::CullMode::Back;
  s.front_face = o.front_face == FrontFace::Clockwise ? raster::FrontFace::Clockwise
                                                      : raster::FrontFace::CounterClockwise;
  s.rasterizer = o.rasterizer == Rasterizer::Scanline ? raster::RasterizerKind::Scanline
                                                      : raster::RasterizerKind::Tiled;
  constexpr raster::DepthFunc kFuncs[] = {
      raster::DepthFunc::Less,         raster::DepthFunc::LessEqual, raster::DepthFunc::Greater,
      raster::DepthFunc::GreaterEqual, raster::DepthFunc::Equal,     raster::DepthFunc::Always};
  s.depth_func = kFuncs[std::min<size_t>(static_cast<size_t>(o.depth_func), 5)];
  s.hidden_surface = o.hidden_surface == HiddenSurface::Painter ? raster::HiddenSurface::Painter
                                                                : raster::HiddenSurface::ZBuffer;
  if (o.shading) {
    constexpr scene::ShadingMode kModes[] = {scene::ShadingMode::Flat, scene::ShadingMode::Gouraud,
                                             scene::ShadingMode::Phong, scene::ShadingMode::Unlit};
    s.shading = kModes[std::min<size_t>(static_cast<size_t>(*o.shading), 3)];
  }
  s.edges = o.edges == Edges::Wireframe ? raster::EdgeMode::Wireframe
            : o.edges == Edges::Overlay ? raster::EdgeMode::Overlay
                                        : raster::EdgeMode::None;
  s.line_clip = o.line_clip == LineClip::CohenSutherland ? raster::LineClip::CohenSutherland
                                                         : raster::LineClip::LiangBarsky;
  const NprOptions& n = o.npr;
  s.npr.toon_bands = n.toon_bands;
  s.npr.lines = n.lines, s.npr.image_edges = n.image_edges, s.npr.hatching = n.hatching;
  s.npr.line_width = n.line_width;
  s.npr.crease_angle_deg = n.crease_angle_deg;
  s.npr.hatch_scale = n.hatch_scale;
  s.npr.line_color = {n.line_color[0], n.line_color[1], n.line_color[2]};
  s.progress = job.progress;
  s.camera = &job.camera;
  return s;
}

void allocate_aovs(const Job& job, Frame& frame) {
  const size_t n = size_t(job.width) * size_t(job.height);
  for (int a = 0; a < kAovCount; ++a) {
    const Aov aov = static_cast<Aov>(a);
    if (!job.wants(aov)) continue;
    const size_t size = n * size_t(aov_channels(aov));
    if (auto* f = const_cast<std::vector<float>*>(frame.floats(aov)))
      f->assign(size, aov == Aov::Depth || aov == Aov::Distance ? kNoSurface : 0.0f);
    else
      const_cast<std::vector<uint32_t>*>(frame.integers(aov))->assign(size, 0u);
  }
}

void take_raster_aovs(raster::Framebuffer& fb, const Job& job, Frame& frame) {
  raster::AovBuffers& a = fb.aov;
  take_planes(fb, &a.depth, 1, frame.depth, true);
  take_planes(fb, &a.distance, 1, frame.distance, true);
  take_planes(fb, a.normal_world, 3, frame.normal);
  take_planes(fb, a.normal_view, 3, frame.normal_view);
  take_planes(fb, &a.object_id, 1, frame.object_id);
  take_planes(fb, &a.triangle_id, 1, frame.triangle_id);
  take_planes(fb, &a.material_id, 1, frame.material_id);
  take_planes(fb, &a.mask, 1, frame.mask);
  take_planes(fb, a.albedo, 3, frame.albedo);
  take_planes(fb, a.uv, 2, frame.uv);
  if (job.wants(Aov::Overdraw)) take_planes(fb, &fb.overdraw, 1, frame.overdraw);
}

void take_raster_color(raster::Framebuffer& fb, Frame& frame) {
  frame.color.resize(size_t(fb.width) * size_t(fb.height) * 3);
  const std::vector<float>* planes[3] = {&fb.r, &fb.g, &fb.b};
  tile_runs(fb, [&](int row, int x0, int n, size_t slot) {
    float* dst = &frame.color[(size_t(row) * size_t(fb.width) + size_t(x0)) * 3];
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < n; ++i) dst[size_t(i) * 3 + size_t(k)] = (*planes[k])[slot + size_t(i)];
  });
  // Nothing needs the colour, depth and sample planes any more: free them before the AOVs'
  // copies are made.
  for (std::vector<float>* v :
       {&fb.r, &fb.g, &fb.b, &fb.depth, &fb.sample_r, &fb.sample_g, &fb.sample_b, &fb.sample_depth})
    std::vector<float>().swap(*v);
}

uint32_t raster_aov_bits(const Job& job) {
  uint32_t bits = 0;
  const std::pair<Aov, uint32_t> map[] = {
      {Aov::Depth, raster::kAovDepth},           {Aov::Distance, raster::kAovDistance},
      {Aov::Normal, raster::kAovNormalWorld},    {Aov::NormalView, raster::kAovNormalView},
      {Aov::ObjectId, raster::kAovObjectId},     {Aov::TriangleId, raster::kAovTriangleId},
      {Aov::MaterialId, raster::kAovMaterialId}, {Aov::Mask, raster::kAovMask},
      {Aov::Albedo, raster::kAovAlbedo},         {Aov::Uv, raster::kAovUv}};
  for (const auto& [aov, bit] : map)
    if (job.wants(aov)) bits |= bit;
  return bits;
}

void render_raster(const Job& job, Frame& frame) {
  const raster::RasterSettings settings = raster_settings(job);
  int msaa = 1, ssaa = 1;
  switch (job.options.antialias) {
    case Antialias::Msaa2:
      msaa = 2;
      break;
    case Antialias::Msaa4:
      msaa = 4;
      break;
    case Antialias::Msaa8:
      msaa = 8;
      break;
    case Antialias::Ssaa2:
      ssaa = 2;
      break;
    case Antialias::Ssaa3:
      ssaa = 3;
      break;
    case Antialias::Ssaa4:
      ssaa = 4;
      break;
    default:
      break;
  }
  if (msaa > 1 && settings.rasterizer == raster::RasterizerKind::Scanline)
    raise("multisampling (msaa) needs the tiled rasterizer");
  auto fb = take(raster::make_framebuffer(job.width, job.height, job.wants(Aov::Overdraw),
                                          raster_aov_bits(job), msaa));
  const auto stats =
      take_checked(ssaa > 1 ? raster::render_supersampled(job.scene, settings, ssaa, fb)
                            : raster::render(job.scene, settings, fb),
                   job, "raster");
  if (job.options.raster.keep_window_depth) {
    std::vector<float>* depth = &fb.depth;
    take_planes(fb, depth, 1, frame.window_depth);
  }
  take_raster_color(fb, frame);
  take_raster_aovs(fb, job, frame);
  frame.stats.spp = uint32_t(msaa * ssaa * ssaa);
  frame.stats.report = raster_report(stats, parallel::Executor(settings.threads).threads());
}

}  // namespace candela::api
