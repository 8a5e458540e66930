// The rasterization pipeline: the one place that knows the stage order (see pipeline.h).
// Per draw: the vertex stage, then the triangle stages (assemble.h) over fixed chunks of
// triangles on all threads. Chunks wait, binned, until enough set-up triangles have gathered
// (as llvmpipe flushes its scene); then every tile, on any thread, applies the triangles of
// the waiting chunks in chunk order, which is submission order. So the picture does not depend
// on the thread count. Sorted triangles (painter's algorithm, blending) are collected in
// submission order and drawn at the end, back to front. The debug pixel's covering triangles
// are gathered per chunk and appended in chunk order too.
#include "raster/pipeline.h"

#include <algorithm>
#include <numeric>
#include <span>
#include <utility>

#include "core/timer.h"
#include "parallel/parallel_for.h"
#include "raster/draw_state.h"
#include "raster/fragment/hierarchical_depth.h"
#include "raster/fragment/output.h"
#include "raster/frame_memory.h"
#include "raster/geometry/assemble.h"
#include "raster/geometry/cull.h"
#include "raster/geometry/user_planes.h"
#include "raster/geometry/vertex_transform.h"
#include "raster/npr/npr_passes.h"
#include "raster/rasterize/bin.h"
#include "raster/rasterize/scan.h"
#include "raster/rasterize/scanline.h"
#include "raster/wireframe.h"
#include "scene/camera.h"
#include "scene/clip_planes.h"

namespace candela::raster {
namespace {

// Set-up triangles gathered before the tiles draw them: few enough (about 3 MB of setups) that
// the tiles read them back from cache, enough to amortise the flush over the tiles.
constexpr size_t kSetupBatch = size_t{1} << 13;
constexpr size_t kMaxWaitingChunks = 64;
// Chunks assembled at once per thread: the wave ends at the next flush check.
constexpr size_t kChunksPerThread = 2;
// How many of a tile's triangles ahead the tile loop prefetches their setups, and how many of
// each setup's cache lines (edges, box, depth, 1/w and the first varyings: what every
// triangle reads).
constexpr size_t kPrefetchAhead = 4;
constexpr size_t kPrefetchLines = 4;

void prefetch_setup(const TriangleSetup& t) {
  const char* p = reinterpret_cast<const char*>(&t);
  for (size_t line = 0; line < kPrefetchLines; ++line) __builtin_prefetch(p + 64 * line);
}

// A triangle covering at least this much of a tile is tested against the tile's depth bound
// first (hierarchical_depth.h); smaller ones go straight to their pixels.
constexpr int kDepthBoundArea = 1024;

void add_geometry_counts(RasterStats& s, const RasterStats& c) {
  s.triangles_submitted += c.triangles_submitted;
  s.triangles_invalid += c.triangles_invalid;
  s.triangles_degenerate += c.triangles_degenerate;
  s.triangles_culled += c.triangles_culled;
  s.triangles_clipped += c.triangles_clipped;
  s.triangles_clip_rejected += c.triangles_clip_rejected;
  s.triangles_from_clipping += c.triangles_from_clipping;
  s.triangles_rasterized += c.triangles_rasterized;
  s.tile_bins += c.tile_bins;
}

class FrameRenderer {
 public:
  FrameRenderer(const RasterSettings& s, Framebuffer& fb, parallel::Executor& ex, RasterStats& st,
                FrameMemory& memory, Color background)
      : settings_(s), fb_(fb), executor_(ex), stats_(st), mem_(memory), background_(background) {
    const size_t tiles = size_t(fb.tiles_x) * size_t(fb.tiles_y);
    mem_.tile_counters.assign(tiles, FragmentCounters{});
    mem_.tile_depth.assign(tiles, TileDepthBound{});
    // The scanline reference draws outside the tile loop: clear everything now. The tiled
    // rasterizer clears each tile when it first draws into it.
    const bool clear_now = s.rasterizer == RasterizerKind::Scanline;
    if (clear_now) clear(fb, background);
    mem_.tile_cleared.assign(tiles, clear_now ? 1 : 0);
    mem_.sorted.setups.clear();
    mem_.sorted.deferred.clear();
    mem_.sorted.deferred_keys.clear();
  }

  // The triangle stages of one draw, chunk by chunk on all threads.
  void draw(const AssemblyInput& in) {
    const size_t n = in.mesh.triangle_count();
    const size_t chunks = (n + kChunkTriangles - 1) / kChunkTriangles;
    for (size_t c0 = 0; c0 < chunks;) {
      if (waiting_ == kMaxWaitingChunks) flush();
      const size_t per_wave = kChunksPerThread * size_t(std::max(1, executor_.threads()));
      const size_t wave = std::min({per_wave, kMaxWaitingChunks - waiting_, chunks - c0});
      if (mem_.chunks.size() < waiting_ + wave) mem_.chunks.resize(waiting_ + wave);
      executor_.parallel_for(wave, 1, [&](size_t begin, size_t end) {
        for (size_t k = begin; k < end; ++k) {
          const size_t first = (c0 + k) * kChunkTriangles;
          assemble_chunk(in, first, std::min(n, first + kChunkTriangles),
                         mem_.chunks[waiting_ + k]);
        }
      });
      for (size_t k = 0; k < wave; ++k) {
        GeometryChunk& c = mem_.chunks[waiting_ + k];
        add_geometry_counts(stats_, c.stats);
        // Chunk order is submission order: the same list for any thread count.
        if (settings_.debug)
          settings_.debug->covering.insert(settings_.debug->covering.end(), c.covering.begin(),
                                           c.covering.end());
        waiting_setups_ += c.setups.size();
        // Sorted later, in submission order.
        mem_.sorted.deferred.insert(mem_.sorted.deferred.end(), c.deferred.begin(),
                                    c.deferred.end());
        mem_.sorted.deferred_keys.insert(mem_.sorted.deferred_keys.end(), c.deferred_keys.begin(),
                                         c.deferred_keys.end());
      }
      waiting_ += wave;
      c0 += wave;
      if (waiting_setups_ >= kSetupBatch) flush();
    }
  }

  // The waiting chunks, then the sorted triangles farthest first (by the sum of their corners'
  // window depths, ties in submission order), then every tile nothing was drawn into is
  // cleared; the counters are summed.
  void finish() {
    flush();
    GeometryChunk& sorted = mem_.sorted;
    if (!sorted.deferred.empty()) {
      std::vector<uint32_t> order(sorted.deferred.size());
      std::iota(order.begin(), order.end(), 0u);
      std::stable_sort(order.begin(), order.end(), [&](uint32_t i, uint32_t j) {
        return sorted.deferred_keys[i] > sorted.deferred_keys[j];
      });
      for (uint32_t i : order) sorted.setups.push_back(sorted.deferred[i]);
      stats_.tile_bins += bin_triangles(sorted.setups, fb_.tiles_x, fb_.tiles_y, sorted.bins);
      const GeometryChunk* only = &sorted;
      draw_tiles({&only, 1});
    }
    executor_.parallel_for(mem_.tile_cleared.size(), 16, [&](size_t begin, size_t end) {
      for (size_t tile = begin; tile < end; ++tile)
        if (!mem_.tile_cleared[tile]) clear_tile(fb_, tile, background_);
    });
    FragmentCounters total;
    for (const FragmentCounters& c : mem_.tile_counters) total += c;
    stats_.fragments_covered = total.covered;
    stats_.depth_failures = total.depth_failed;
    stats_.fragments_shaded = total.shaded;
    stats_.fragments_discarded = total.discarded;
  }

  bool painter() const { return settings_.hidden_surface == HiddenSurface::Painter; }

  FragmentContext ctx;

 private:
  void flush() {
    if (waiting_ == 0) return;
    std::vector<const GeometryChunk*> chunks(waiting_);
    for (size_t k = 0; k < waiting_; ++k) chunks[k] = &mem_.chunks[k];
    draw_tiles(chunks);
    waiting_ = 0;
    waiting_setups_ = 0;
  }

  // Every tile draws the chunks' triangles, chunk after chunk.
  void draw_tiles(std::span<const GeometryChunk* const> chunks) {
    Stopwatch sw;
    if (settings_.rasterizer == RasterizerKind::Scanline) {
      FragmentCounters& c = mem_.tile_counters[0];
      for (const GeometryChunk* chunk : chunks)
        for (const TriangleSetup& t : chunk->setups) {
          mem_.spans.clear();
          scanline_spans(t, mem_.spans);
          draw_spans(ctx, t, mem_.spans, c);
        }
      stats_.ms_raster += sw.milliseconds();
      return;
    }
    const int samples = fb_.samples;
    const DepthFunc f = ctx.depth_func;
    const bool bounded =
        samples == 1 && ctx.depth_write && (f == DepthFunc::Less || f == DepthFunc::LessEqual);
    executor_.parallel_for(mem_.tile_counters.size(), 1, [&](size_t begin, size_t end) {
      BlockMask blocks[kMaxBlocksPerTile];
      std::vector<SampleMask> pixels(samples > 1 ? kTilePixels : 0);
      for (size_t tile = begin; tile < end; ++tile) {
        const int tx = static_cast<int>(tile % size_t(fb_.tiles_x)) * kTileSize;
        const int ty = static_cast<int>(tile / size_t(fb_.tiles_x)) * kTileSize;
        FragmentCounters& counters = mem_.tile_counters[tile];
        TileDepthBound& bound = mem_.tile_depth[tile];
        for (const GeometryChunk* chunk : chunks) {
          const std::span<const uint32_t> list = chunk->bins.tile(tile);
          if (list.empty()) continue;
          if (!mem_.tile_cleared[tile]) {
            clear_tile(fb_, tile, background_);
            mem_.tile_cleared[tile] = 1;
          }
          // The setups of one tile are far apart in memory: fetch them ahead of use.
          const size_t listed = list.size();
          for (size_t k = 0; k < std::min(kPrefetchAhead, listed); ++k)
            prefetch_setup(chunk->setups[list[k]]);
          for (size_t k = 0; k < listed; ++k) {
            if (k + kPrefetchAhead < listed)
              prefetch_setup(chunk->setups[list[k + kPrefetchAhead]]);
            const TriangleSetup& t = chunk->setups[list[k]];
            if (samples > 1) {
              const int n = scan_tile_samples(t, samples, tx, ty, pixels.data());
              draw_sample_masks(ctx, t, pixels.data(), n, counters);
              continue;
            }
            if (bounded && occluded(t, tx, ty, tile, bound, blocks, counters)) continue;
            draw_tile(ctx, t, tx, ty, blocks, counters);
            bound.stale = true;
          }
        }
      }
    });
    stats_.ms_raster += sw.milliseconds();
  }

  // Hierarchical depth for a large triangle: true (its covered pixels counted as depth
  // failures) when it lies behind everything the tile holds.
  bool occluded(const TriangleSetup& t, int tx, int ty, size_t tile, TileDepthBound& bound,
                BlockMask* blocks, FragmentCounters& counters) const {
    const int x0 = std::max(tx, t.min_x), x1 = std::min(tx + kTileSize - 1, t.max_x);
    const int y0 = std::max(ty, t.min_y), y1 = std::min(ty + kTileSize - 1, t.max_y);
    if ((x1 - x0 + 1) * (y1 - y0 + 1) < kDepthBoundArea) return false;
    if (bound.stale) {
      bound.z_max = tile_max_depth(fb_.depth.data() + tile * kTilePixels);
      bound.stale = false;
    }
    if (!behind(t, x0, y0, x1, y1, bound.z_max, ctx.depth_func)) return false;
    const int n = scan_tile(t, tx, ty, blocks);
    size_t covered = 0;
    for (int k = 0; k < n; ++k) covered += static_cast<size_t>(__builtin_popcount(blocks[k].mask));
    counters.covered += covered;
    counters.depth_failed += covered;
    return true;
  }

  const RasterSettings& settings_;
  Framebuffer& fb_;
  parallel::Executor& executor_;
  RasterStats& stats_;
  FrameMemory& mem_;
  Color background_;
  size_t waiting_ = 0, waiting_setups_ = 0;
};

scene::ShadingMode shading_for(const scene::Material& m, const scene::Mesh& mesh,
                               const RasterSettings& s) {
  scene::ShadingMode mode = s.shading.value_or(m.shading);
  // Without vertex normals there is nothing to interpolate: fall back to face normals.
  if (mesh.normals.size() != mesh.positions.size() &&
      (mode == scene::ShadingMode::Gouraud || mode == scene::ShadingMode::Phong))
    mode = scene::ShadingMode::Flat;
  return mode;
}

// What the fragment stages share for the whole frame: targets, lights, depth rule, AOV rays.
void init_fragment_context(FragmentContext& ctx, const scene::Scene& scene,
                           const scene::CameraMatrices& cam, bool orthographic,
                           std::span<const shading::ShadingLight> lights, bool painter,
                           DepthFunc depth_func, Framebuffer& fb) {
  ctx.fb = &fb;
  ctx.lights = lights;
  ctx.ambient = scene.ambient_light;
  ctx.depth_func = painter ? DepthFunc::Always : depth_func;
  ctx.depth_write = !painter;
  ctx.world_from_view = inverse(cam.view_from_world).value_or(Mat4{});
  ctx.view_rays = scene::make_view_rays(cam.clip_from_view, orthographic);
}

// Whether the sphere lies wholly on the cut-away side of one of the planes.
bool outside_a_plane(const scene::WorldClipPlanes& planes, const Sphere& s) {
  for (int k = 0; k < planes.count; ++k) {
    const Vec4& p = planes.plane[k];
    const Vec3 n = p.xyz();
    if (dot(n, s.center) + p.w < -s.radius * length(n)) return true;
  }
  return false;
}

// Stage 2, object culling: false when the instance's bounding sphere lies outside the frustum
// or wholly cut away by one of its clip planes (or it has no triangles); counts the instance's
// fate either way.
bool instance_visible(const Frustum& frustum, const scene::WorldClipPlanes& planes,
                      const scene::Instance& inst, const scene::Mesh& mesh, RasterStats& stats) {
  ++stats.instances;
  const Sphere local = bounding_sphere(scene::mesh_bounds(mesh));
  const Sphere world{transform_point(inst.world_from_object, local.center),
                     local.radius * max_scale(inst.world_from_object)};
  const Containment where = classify_sphere(frustum, world);
  if (where == Containment::Outside || mesh.triangle_count() == 0 ||
      outside_a_plane(planes, world)) {
    ++stats.instances_culled;
    stats.triangles_submitted += mesh.triangle_count();
    return false;
  }
  ++(where == Containment::Inside ? stats.instances_inside : stats.instances_intersecting);
  return true;
}

// The draw of one instance: material, shading frequency, textures and the varying layout that
// its shading and the wanted AOVs need.
DrawState make_draw(const scene::Scene& scene, const scene::Instance& inst, const scene::Mesh& mesh,
                    const RasterSettings& settings, uint32_t aovs, bool orthographic) {
  DrawState draw;
  draw.material = &scene.materials[inst.material];
  draw.phong = shading::phong_model(*draw.material);
  draw.metal_roughness = draw.material->metal_roughness();
  draw.shading = shading_for(*draw.material, mesh, settings);
  const auto texture_of = [&](const scene::TextureRef& ref) -> const scene::Texture* {
    return ref.valid() && ref.texture < scene.textures.size() ? &scene.textures[ref.texture]
                                                              : nullptr;
  };
  if (const scene::ToonModel* t = draw.material->toon()) {
    draw.toon = *t;
  } else if (settings.npr.toon_bands > 0) {
    scene::ToonModel t;
    t.bands = settings.npr.toon_bands;
    t.ka = draw.phong.ka, t.kd = draw.phong.kd, t.ks = draw.phong.ks;
    t.shininess = draw.phong.shininess, t.specular_color = draw.phong.specular_color;
    draw.toon = t;
  }
  if (draw.toon) draw.metal_roughness = nullptr;  // toon replaces the glTF lighting too
  draw.color_texture = texture_of(draw.material->color_texture);
  draw.emissive_texture = texture_of(draw.material->emissive_texture);
  if (draw.shading == scene::ShadingMode::Phong) {
    draw.normal_texture = texture_of(draw.material->normal_texture);
    if (draw.metal_roughness) {
      draw.metallic_roughness_texture =
          texture_of(draw.metal_roughness->metallic_roughness_texture);
      draw.occlusion_texture = texture_of(draw.metal_roughness->occlusion_texture);
    }
  }
  LayoutNeeds needs;
  needs.textured = draw.color_texture || draw.emissive_texture || draw.normal_texture ||
                   draw.metallic_roughness_texture || draw.occlusion_texture;
  needs.geometry = (aovs & (kAovDepth | kAovDistance | kAovNormalWorld | kAovNormalView)) != 0;
  needs.albedo = (aovs & kAovAlbedo) != 0;
  needs.uv = (aovs & kAovUv) != 0;
  needs.checker = draw.material->checker_size > 0;
  draw.layout = make_layout(draw.shading, needs);
  draw.material_index = inst.material;
  draw.num_varyings = draw.layout.count;
  draw.blend = draw.material->alpha_mode == scene::AlphaMode::Blend;
  draw.mask = draw.material->alpha_mode == scene::AlphaMode::Mask;
  draw.orthographic = orthographic;
  draw.node = inst.node;
  return draw;
}

// Stage 1 for one instance: its matrices, then every vertex transformed (and lit for Gouraud).
void transform_instance(const scene::Mesh& mesh, const scene::Instance& inst,
                        const scene::CameraMatrices& cam, const DrawState& draw,
                        std::span<const shading::ShadingLight> lights, Color ambient,
                        Viewport viewport, const UserClipPlanes& user_planes,
                        parallel::Executor& executor, TransformedVertices& tv) {
  VertexTransformInput vin;
  vin.user_planes = user_planes;
  vin.view_from_object = cam.view_from_world * inst.world_from_object;
  vin.clip_from_object = cam.clip_from_view * vin.view_from_object;
  vin.normal_view_from_object = normal_matrix(vin.view_from_object);
  vin.draw = &draw;
  vin.lights = lights;
  vin.ambient = ambient;
  vin.viewport = viewport;
  transform_vertices(mesh, vin, executor, tv);
}

// The view whose eye space the scene's eye-space clip planes are given in: the scene camera's,
// also when another camera draws (a plane is part of the scene, not of a view).
Mat4 eye_view_from_world(const scene::Scene& scene, const scene::CameraMatrices& drawn,
                         const RasterSettings& settings) {
  if (!settings.camera) return drawn.view_from_world;
  const auto own = scene::camera_matrices(scene.camera, 1.0f);
  return own ? own->view_from_world : drawn.view_from_world;
}

}  // namespace

Result<RasterStats> render(const scene::Scene& scene, const RasterSettings& settings,
                           Framebuffer& fb, FrameMemory* memory) {
  FrameMemory local_memory;
  FrameMemory& mem = memory ? *memory : local_memory;
  Stopwatch total;
  RasterStats stats;
  const scene::Camera& camera = settings.camera ? *settings.camera : scene.camera;
  const auto cam = scene::camera_matrices(camera, float(fb.width) / float(fb.height));
  if (!cam) return cam.error();
  if (scene.materials.empty())
    return Error{"", 0, "scene has no materials (index 0 is the default)"};
  if (Status ok = npr::check(settings.npr); !ok) return ok.error();

  if (const Status planes = scene::check_clip_planes(scene); !planes) return planes.error();
  // Eye-space clip planes belong to the scene's camera, whichever camera draws (clip_planes.h).
  const Mat4 planes_eye_from_world = eye_view_from_world(scene, *cam, settings);
  const Mat4 world_from_clip = inverse(cam->clip_from_world).value_or(Mat4{});

  parallel::Executor executor(settings.threads);
  const std::vector<shading::ShadingLight> lights =
      shading::prepare_lights(scene.lights, cam->view_from_world);
  if (settings.edges == EdgeMode::Wireframe) {
    clear(fb, scene.image.background);
    const WireframeStats w = draw_wireframe(scene, *cam, fb, false, settings.edge_color,
                                            settings.line_clip, &planes_eye_from_world);
    stats.edges_drawn = w.edges, stats.edge_pixels = w.pixels;
    stats.ms_total = total.milliseconds();
    return stats;
  }
  const scene::FlattenResult flat = scene::flatten(scene);
  const Frustum frustum = frustum_planes(cam->clip_from_world);
  const Viewport viewport{fb.width, fb.height};
  const bool ortho = camera.projection == scene::Projection::Orthographic;
  const uint32_t added_planes = settings.npr.image_edges ? add_edge_planes(fb) : 0;

  std::vector<DrawState> draws;
  draws.reserve(flat.instances.size());  // storage reserved: ctx.draws stays valid
  FrameRenderer frame(settings, fb, executor, stats, mem, scene.image.background);
  init_fragment_context(frame.ctx, scene, *cam, ortho, lights, frame.painter(), settings.depth_func,
                        fb);
  const bool exact_depth = (fb.aov.enabled & (kAovDepth | kAovDistance)) != 0;
  for (size_t inst_index = 0; inst_index < flat.instances.size(); ++inst_index) {
    const scene::Instance& inst = flat.instances[inst_index];
    if (!report(settings.progress, double(inst_index) / double(flat.instances.size()), "raster")) {
      drop_planes(fb, added_planes);
      return Error{"", 0, "cancelled"};
    }
    const scene::Mesh& mesh = scene.meshes[inst.mesh];
    const scene::WorldClipPlanes world_planes =
        scene::world_clip_planes(scene, inst.node, planes_eye_from_world);
    if (!instance_visible(frustum, world_planes, inst, mesh, stats)) continue;
    const UserClipPlanes user_planes = clip_space_planes(world_planes, world_from_clip);
    const DrawState& draw =
        draws.emplace_back(make_draw(scene, inst, mesh, settings, fb.aov.enabled, ortho));
    const auto draw_index = static_cast<uint32_t>(draws.size() - 1);
    frame.ctx.draws = draws;

    Stopwatch sw_vertex;
    transform_instance(mesh, inst, *cam, draw, lights, scene.ambient_light, viewport, user_planes,
                       executor, mem.vertices);
    stats.vertices += mesh.vertex_count();
    stats.ms_vertex += sw_vertex.milliseconds();

    Stopwatch sw_geometry;
    const double raster_before = stats.ms_raster;
    AssemblyInput in{mesh, mem.vertices, draw, draw_index, lights, scene.ambient_light, viewport};
    in.tiles_x = fb.tiles_x, in.tiles_y = fb.tiles_y;
    in.cull = settings.cull, in.front_face = settings.front_face;
    in.painter = frame.painter();
    in.exact_depth = exact_depth;
    in.margin = fb.samples > 1 ? 1 : 0;
    in.debug = settings.debug;
    in.user_planes = user_planes;
    frame.draw(in);
    stats.ms_geometry += sw_geometry.milliseconds() - (stats.ms_raster - raster_before);
  }
  frame.finish();
  resolve_samples(fb);
  if (settings.npr.hatching || settings.npr.image_edges || settings.npr.lines)
    npr_passes(scene, *cam, ortho, settings, planes_eye_from_world, fb, stats);
  drop_planes(fb, added_planes);
  if (settings.edges == EdgeMode::Overlay) {
    const WireframeStats w = draw_wireframe(scene, *cam, fb, true, settings.edge_color,
                                            settings.line_clip, &planes_eye_from_world);
    stats.edges_drawn = w.edges, stats.edge_pixels = w.pixels;
  }
  report(settings.progress, 1.0, "raster");
  stats.ms_total = total.milliseconds();
  return stats;
}

}  // namespace candela::raster
