// The rasterization pipeline: the one place that knows the stage order (see pipeline.h).
// Geometry (transform, cull, clip, setup, bin) runs in submission order; set-up triangles are
// flushed to the tiles in batches (as llvmpipe flushes its scene), and every tile applies its
// triangles in submission order, so the picture does not depend on the thread count.
#include "raster/pipeline.h"

#include <algorithm>
#include <numeric>
#include <utility>

#include "core/timer.h"
#include "parallel/parallel_for.h"
#include "raster/draw_state.h"
#include "raster/fragment/output.h"
#include "raster/fragment/shade.h"
#include "raster/frame_memory.h"
#include "raster/geometry/clip.h"
#include "raster/geometry/cull.h"
#include "raster/geometry/vertex_transform.h"
#include "raster/rasterize/bin.h"
#include "raster/rasterize/scan.h"
#include "raster/rasterize/scanline.h"
#include "raster/wireframe.h"
#include "scene/camera.h"

namespace candela::raster {
namespace {

// Set-up triangles held before a flush to the tiles: bounds the memory of huge meshes (about
// 9 MB of setups) while keeping every tile's list long enough to amortise the flush.
constexpr size_t kSetupBatch = size_t{1} << 15;

class FrameRenderer {
 public:
  FrameRenderer(const RasterSettings& s, Framebuffer& fb, parallel::Executor& ex, RasterStats& st,
                FrameMemory& memory)
      : settings_(s),
        fb_(fb),
        executor_(ex),
        stats_(st),
        setups_(memory.setups),
        depth_keys_(memory.depth_keys),
        transparent_(memory.transparent),
        transparent_keys_(memory.transparent_keys),
        bins_(memory.bins),
        tile_counters_(memory.tile_counters),
        spans_(memory.spans) {
    setups_.clear();
    setups_.reserve(kSetupBatch);
    depth_keys_.clear();
    transparent_.clear();
    transparent_keys_.clear();
    bins_.reset(fb.tiles_x, fb.tiles_y);
    tile_counters_.assign(bins_.tile.size(), FragmentCounters{});
  }

  // Classifies, orients, sets up and bins one window-space triangle.
  void emit(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c, uint32_t draw,
            uint32_t primitive, bool two_sided, int num_varyings, bool blend) {
    const FaceResult face = classify_face(a, b, c, settings_.cull, settings_.front_face, two_sided);
    if (face == FaceResult::Degenerate) {
      ++stats_.triangles_degenerate;
      return;
    }
    if (face == FaceResult::Culled) {
      ++stats_.triangles_culled;
      return;
    }
    // Setup wants counter-clockwise corners: reverse clockwise ones (same pixels, same rule).
    const bool ccw = signed_area_fixed(a, b, c) > 0;
    // Blended triangles wait for the opaque pass, except under the painter's algorithm, which
    // sorts everything together anyway.
    const bool deferred = blend && !painter();
    std::vector<TriangleSetup>& list = deferred ? transparent_ : setups_;
    TriangleSetup& t = list.emplace_back();
    if (!setup_triangle(a, ccw ? b : c, ccw ? c : b, num_varyings, Viewport{fb_.width, fb_.height},
                        t, fb_.samples > 1 ? 1 : 0)) {
      list.pop_back();
      return;
    }
    t.draw = draw;
    t.primitive = primitive;
    if (const int at = ctx.draws[draw].layout.position; at >= 0 && wants_exact_depth_) {
      const auto p = [&](const WindowVertex& v) {
        return Vec3{v.var[at], v.var[at + 1], v.var[at + 2]};
      };
      const Vec3 n = normalize(cross(p(b) - p(a), p(c) - p(a)));
      t.view_normal = n;
      t.view_d = dot(n, p(a));
    }
    t.front_facing = face == FaceResult::Front;
    ++stats_.triangles_rasterized;
    if (settings_.debug && covers(t, settings_.debug->x, settings_.debug->y)) {
      const DrawState& d = ctx.draws[draw];
      settings_.debug->covering.push_back(
          {d.node, d.material_index, primitive,
           eval_plane(t.z, t, settings_.debug->x, settings_.debug->y), t.front_facing, blend});
    }
    if (deferred || painter()) {
      (deferred ? transparent_keys_ : depth_keys_).push_back(a.z + b.z + c.z);
      return;
    }
    stats_.tile_bins +=
        static_cast<size_t>(bin_triangle(bins_, t, static_cast<uint32_t>(setups_.size() - 1)));
    if (setups_.size() >= kSetupBatch) flush();
  }

  // Farthest first by the centroid's depth, ties in submission order; then binned in that order.
  // The painter's algorithm applies it to everything, the transparent pass to blended triangles.
  void sort_back_to_front(std::vector<TriangleSetup>& list, std::vector<float>& keys) {
    std::vector<uint32_t> order(list.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t i, uint32_t j) { return keys[i] > keys[j]; });
    setups_.clear();
    bins_.clear();
    for (uint32_t i : order) setups_.push_back(list[i]);
    for (uint32_t i = 0; i < setups_.size(); ++i)
      stats_.tile_bins += static_cast<size_t>(bin_triangle(bins_, setups_[i], i));
    keys.clear();
  }

  void flush() {
    if (setups_.empty()) return;
    Stopwatch sw;
    if (settings_.rasterizer == RasterizerKind::Scanline) {
      FragmentCounters& c = tile_counters_[0];
      for (const TriangleSetup& t : setups_) {
        spans_.clear();
        scanline_spans(t, spans_);
        draw_spans(ctx, t, spans_, c);
      }
    } else {
      const int samples = fb_.samples;
      executor_.parallel_for(bins_.tile.size(), 1, [&](size_t begin, size_t end) {
        BlockMask blocks[kMaxBlocksPerTile];
        std::vector<SampleMask> pixels(samples > 1 ? kTilePixels : 0);
        for (size_t tile = begin; tile < end; ++tile) {
          const int tx = static_cast<int>(tile % bins_.tiles_x) * kTileSize;
          const int ty = static_cast<int>(tile / bins_.tiles_x) * kTileSize;
          for (uint32_t idx : bins_.tile[tile]) {
            const TriangleSetup& t = setups_[idx];
            if (samples > 1) {
              const int n = scan_tile_samples(t, samples, tx, ty, pixels.data());
              draw_sample_masks(ctx, t, pixels.data(), n, tile_counters_[tile]);
            } else {
              const int n = scan_tile(t, tx, ty, blocks);
              draw_blocks(ctx, t, blocks, n, tile_counters_[tile]);
            }
          }
        }
      });
    }
    setups_.clear();
    bins_.clear();
    stats_.ms_raster += sw.milliseconds();
  }

  void finish() {
    if (painter()) {
      std::vector<TriangleSetup> all;
      all.swap(setups_);
      sort_back_to_front(all, depth_keys_);
    }
    flush();
    if (!transparent_.empty()) {
      sort_back_to_front(transparent_, transparent_keys_);
      transparent_.clear();
      flush();
    }
    FragmentCounters total;
    for (const FragmentCounters& c : tile_counters_) total += c;
    stats_.fragments_covered = total.covered;
    stats_.depth_failures = total.depth_failed;
    stats_.fragments_shaded = total.shaded;
    stats_.fragments_discarded = total.discarded;
  }

  bool painter() const { return settings_.hidden_surface == HiddenSurface::Painter; }
  bool wants_exact_depth_ = false;

  FragmentContext ctx;

 private:
  const RasterSettings& settings_;
  Framebuffer& fb_;
  parallel::Executor& executor_;
  RasterStats& stats_;
  std::vector<TriangleSetup>& setups_;
  std::vector<float>& depth_keys_;
  std::vector<TriangleSetup>& transparent_;
  std::vector<float>& transparent_keys_;
  Bins& bins_;
  std::vector<FragmentCounters>& tile_counters_;
  std::vector<Span>& spans_;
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

  parallel::Executor executor(settings.threads);
  const std::vector<shading::ShadingLight> lights =
      shading::prepare_lights(scene.lights, cam->view_from_world);
  clear(fb, scene.image.background);
  if (settings.edges == EdgeMode::Wireframe) {
    const WireframeStats w =
        draw_wireframe(scene, *cam, fb, false, settings.edge_color, settings.line_clip);
    stats.edges_drawn = w.edges, stats.edge_pixels = w.pixels;
    stats.ms_total = total.milliseconds();
    return stats;
  }
  const scene::FlattenResult flat = scene::flatten(scene);
  const Frustum frustum = frustum_planes(cam->clip_from_world);
  const Viewport viewport{fb.width, fb.height};
  const bool ortho = camera.projection == scene::Projection::Orthographic;

  std::vector<DrawState> draws;
  draws.reserve(flat.instances.size());
  FrameRenderer frame(settings, fb, executor, stats, mem);
  frame.ctx.fb = &fb;
  frame.ctx.lights = lights;
  frame.ctx.ambient = scene.ambient_light;
  frame.ctx.depth_func = frame.painter() ? DepthFunc::Always : settings.depth_func;
  frame.ctx.depth_write = !frame.painter();
  frame.ctx.world_from_view = inverse(cam->view_from_world).value_or(Mat4{});
  frame.ctx.view_rays = scene::make_view_rays(cam->clip_from_view, ortho);
  frame.wants_exact_depth_ = (fb.aov.enabled & (kAovDepth | kAovDistance)) != 0;

  TransformedVertices& tv = mem.vertices;
  for (size_t inst_index = 0; inst_index < flat.instances.size(); ++inst_index) {
    const scene::Instance& inst = flat.instances[inst_index];
    if (!report(settings.progress, double(inst_index) / double(flat.instances.size()), "raster"))
      return Error{"", 0, "cancelled"};
    const scene::Mesh& mesh = scene.meshes[inst.mesh];
    ++stats.instances;
    const Sphere local = bounding_sphere(scene::mesh_bounds(mesh));
    const Sphere world{transform_point(inst.world_from_object, local.center),
                       local.radius * max_scale(inst.world_from_object)};
    const Containment where = classify_sphere(frustum, world);
    if (where == Containment::Outside || mesh.triangle_count() == 0) {
      ++stats.instances_culled;
      stats.triangles_submitted += mesh.triangle_count();
      continue;
    }
    ++(where == Containment::Inside ? stats.instances_inside : stats.instances_intersecting);

    DrawState& draw = draws.emplace_back();
    draw.material = &scene.materials[inst.material];
    draw.phong = shading::phong_model(*draw.material);
    draw.metal_roughness = draw.material->metal_roughness();
    draw.shading = shading_for(*draw.material, mesh, settings);
    const auto texture_of = [&](const scene::TextureRef& ref) -> const scene::Texture* {
      return ref.valid() && ref.texture < scene.textures.size() ? &scene.textures[ref.texture]
                                                                : nullptr;
    };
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
    const uint32_t aovs = fb.aov.enabled;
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
    draw.orthographic = ortho;
    draw.node = inst.node;
    const auto draw_index = static_cast<uint32_t>(draws.size() - 1);
    frame.ctx.draws = draws;  // storage reserved above: pointers stay valid

    Stopwatch sw_vertex;
    VertexTransformInput vin;
    vin.view_from_object = cam->view_from_world * inst.world_from_object;
    vin.clip_from_object = cam->clip_from_view * vin.view_from_object;
    vin.normal_view_from_object = normal_matrix(vin.view_from_object);
    vin.draw = &draw;
    vin.lights = lights;
    vin.ambient = scene.ambient_light;
    vin.viewport = viewport;
    transform_vertices(mesh, vin, executor, tv);
    stats.vertices += mesh.vertex_count();
    stats.ms_vertex += sw_vertex.milliseconds();

    Stopwatch sw_geometry;
    const double raster_before = stats.ms_raster;
    const bool flat_shaded = draw.shading == scene::ShadingMode::Flat;
    const bool two_sided = draw.material->two_sided;
    const int nv = draw.num_varyings;
    const size_t nvert = mesh.vertex_count();
    ClippedPolygon poly;
    WindowVertex win[kMaxClippedVertices];
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      ++stats.triangles_submitted;
      const auto primitive = static_cast<uint32_t>(t / 3);
      const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
      if (i0 >= nvert || i1 >= nvert || i2 >= nvert || !is_finite(tv.clip[i0].pos) ||
          !is_finite(tv.clip[i1].pos) || !is_finite(tv.clip[i2].pos)) {
        ++stats.triangles_invalid;
        continue;
      }
      const uint8_t oc0 = tv.outcode[i0], oc1 = tv.outcode[i1], oc2 = tv.outcode[i2];
      if (oc0 & oc1 & oc2) {  // all three outside one plane
        ++stats.triangles_clip_rejected;
        continue;
      }
      Color face{};
      if (flat_shaded) {
        // The vertex stage left each corner's base colour in var[0..2]; a face takes their mean.
        const auto base_of = [&](uint32_t i) {
          return Color{tv.clip[i].var[0], tv.clip[i].var[1], tv.clip[i].var[2]};
        };
        const Color base = (base_of(i0) + base_of(i1) + base_of(i2)) / 3.0f;
        face = flat_face_color(draw, tv.p_view[i0], tv.p_view[i1], tv.p_view[i2], base, lights,
                               scene.ambient_light);
      }
      const auto set_face = [&](float* var) { var[0] = face.x, var[1] = face.y, var[2] = face.z; };
      if ((oc0 | oc1 | oc2) == 0 && tv.window_ok[i0] && tv.window_ok[i1] && tv.window_ok[i2]) {
        if (flat_shaded) {
          win[0] = tv.window[i0], win[1] = tv.window[i1], win[2] = tv.window[i2];
          for (int k = 0; k < 3; ++k) set_face(win[k].var);
          frame.emit(win[0], win[1], win[2], draw_index, primitive, two_sided, nv, draw.blend);
        } else {
          frame.emit(tv.window[i0], tv.window[i1], tv.window[i2], draw_index, primitive, two_sided,
                     nv, draw.blend);
        }
        continue;
      }
      ++stats.triangles_clipped;
      ClipVertex cv[3] = {tv.clip[i0], tv.clip[i1], tv.clip[i2]};
      if (flat_shaded)
        for (ClipVertex& v : cv) set_face(v.var);
      clip_triangle(cv[0], cv[1], cv[2], nv, oc0 | oc1 | oc2, poly);
      if (poly.count < 3) {
        ++stats.triangles_clip_rejected;
        continue;
      }
      bool ok = true;
      for (int k = 0; k < poly.count && ok; ++k) ok = to_window(poly.v[k], viewport, nv, win[k]);
      if (!ok) {
        ++stats.triangles_invalid;
        continue;
      }
      stats.triangles_from_clipping += static_cast<size_t>(poly.count - 2);
      for (int k = 1; k + 1 < poly.count; ++k)
        frame.emit(win[0], win[k], win[k + 1], draw_index, primitive, two_sided, nv, draw.blend);
    }
    stats.ms_geometry += sw_geometry.milliseconds() - (stats.ms_raster - raster_before);
  }
  frame.ctx.draws = draws;
  frame.finish();
  resolve_samples(fb);
  if (settings.edges == EdgeMode::Overlay) {
    const WireframeStats w =
        draw_wireframe(scene, *cam, fb, true, settings.edge_color, settings.line_clip);
    stats.edges_drawn = w.edges, stats.edge_pixels = w.pixels;
  }
  report(settings.progress, 1.0, "raster");
  stats.ms_total = total.milliseconds();
  return stats;
}

}  // namespace candela::raster
