// The ray tracers' AOVs (frame.h): one ray through each pixel centre, the rays the renderers
// shoot for one sample per pixel (camera_ray at (x + 1/2, y + 1/2)), into the same prepared
// scene. As in the rasterizer, Mask cut-outs are absent, Blend surfaces add their alpha to the
// mask (a + m (1 - a), front to back: m = 1 - prod(1 - a)) and the labels and geometry come from
// the first surface that is not blended. Overdraw is the depth complexity: every surface the ray
// crosses, up to kMaxCrossings.
#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/progress.h"
#include "render/job.h"
#include "trace/ray_cone.h"
#include "trace/ray_offset.h"
#include "trace/surface_shading.h"

namespace candela::api {
namespace {

constexpr uint32_t kMaxCrossings = 1024;

// Surfaces along the ray, each counted once (continuations from past each hit).
uint32_t crossings(const trace::TraceScene& s, trace::Ray ray) {
  uint32_t n = 0;
  trace::SceneHit hit;
  while (n < kMaxCrossings && trace::intersect(s, ray, hit)) {
    ++n;
    const trace::SurfacePoint sp = trace::surface_point(s, ray, hit);
    ray.o = trace::offset_ray_origin(sp.p, sp.p_error, sp.ng, ray.d);
    ray.t_max -= hit.t;
  }
  return n;
}

}  // namespace

void trace_aovs(const trace::TraceScene& s, const trace::CameraRays& camera, const Job& job,
                parallel::Executor& executor, Frame& frame) {
  allocate_aovs(job, frame);
  const int width = job.width, height = job.height;
  const trace::CameraCone cone = trace::make_camera_cone(camera);
  const Mat4& view = camera.view_from_world;
  const bool geometry = job.wants(Aov::Depth) || job.wants(Aov::Distance) ||
                        job.wants(Aov::Normal) || job.wants(Aov::NormalView) ||
                        job.wants(Aov::ObjectId) || job.wants(Aov::TriangleId) ||
                        job.wants(Aov::MaterialId) || job.wants(Aov::Mask) ||
                        job.wants(Aov::Albedo) || job.wants(Aov::Uv);
  std::atomic<size_t> rows_done{0};
  executor.parallel_for(size_t(height), 4, [&](size_t begin, size_t end) {
    for (size_t row = begin; row < end; ++row) {
      if (cancelled(job.progress)) return;
      const int y = height - 1 - int(row);  // window y is up
      for (int x = 0; x < width; ++x) {
        const size_t i = row * size_t(width) + size_t(x);
        const trace::Ray ray = trace::camera_ray(camera, float(x) + 0.5f, float(y) + 0.5f);
        if (job.wants(Aov::Overdraw)) frame.overdraw[i] = crossings(s, ray);
        if (!geometry) continue;
        const trace::RayCone rc = trace::camera_ray_cone(cone, ray);
        trace::Ray segment = ray;
        float start = 0, clear = 1;  // distance to segment.o; transmittance of blends so far
        for (int layer = 0; layer <= trace::kMaxAlphaLayers; ++layer) {
          trace::SurfaceHit h;
          uint64_t passes = 0;
          if (!trace::find_surface(s, segment, rc, nullptr, h, passes)) break;
          const trace::SurfacePoint sp = trace::surface_point(s, h.segment, h.hit);
          const scene::Material& m = s.scene->materials[sp.material];
          const float distance = start + h.distance;
          const trace::SurfaceShading sh =
              trace::shade_surface(s, sp, h.segment.d, rc.at(distance));
          if (m.alpha_mode == scene::AlphaMode::Blend && layer < trace::kMaxAlphaLayers) {
            const float a = std::clamp(sh.alpha, 0.0f, 1.0f);
            clear *= 1 - a;
            segment = h.segment;
            segment.o = trace::offset_ray_origin(sp.p, sp.p_error, sp.ng, segment.d);
            segment.t_max -= h.hit.t;
            start = distance;
            continue;
          }
          const trace::TraceInstance& inst = s.instances[h.hit.instance];
          if (!frame.mask.empty()) frame.mask[i] = 1;
          if (!frame.depth.empty()) frame.depth[i] = -transform_point(view, sp.p).z;
          if (!frame.distance.empty()) frame.distance[i] = distance;
          Vec3 n = sp.ns;
          if (dot(sp.ng, ray.d) > 0) n = -n;  // facing the camera
          if (!frame.normal.empty())
            for (int c = 0; c < 3; ++c) frame.normal[3 * i + size_t(c)] = n[c];
          if (!frame.normal_view.empty()) {
            const Vec3 nv = normalize(transform_vector(view, n));
            for (int c = 0; c < 3; ++c) frame.normal_view[3 * i + size_t(c)] = nv[c];
          }
          if (!frame.object_id.empty()) frame.object_id[i] = inst.node + 1;
          if (!frame.triangle_id.empty())
            frame.triangle_id[i] = h.hit.triangle == trace::kNoHit ? 0 : h.hit.triangle + 1;
          if (!frame.material_id.empty()) frame.material_id[i] = sp.material + 1;
          if (!frame.albedo.empty())
            for (int c = 0; c < 3; ++c) frame.albedo[3 * i + size_t(c)] = sh.base[c];
          if (!frame.uv.empty()) frame.uv[2 * i] = sp.uv.x, frame.uv[2 * i + 1] = sp.uv.y;
          break;
        }
        if (!frame.mask.empty()) frame.mask[i] = 1 - (1 - frame.mask[i]) * clear;
      }
      report(job.progress, double(++rows_done) / double(height), "aovs");
    }
  });
}

}  // namespace candela::api
