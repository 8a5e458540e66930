// Primary rays: the inverse of the rasterizer's projection (see camera_rays.h). NDC
// x = 2 wx / W - 1 and y = 2 wy / H - 1 map back to view space through the projection's own
// diagonal entries, then to world space through the inverse of view_from_world.
#include "trace/camera_rays.h"

#include "scene/camera.h"

namespace candela::trace {

Result<CameraRays> make_camera_rays(const scene::Camera& camera, int width, int height) {
  if (width < 1 || height < 1) return Error{"", 0, "image size must be positive"};
  auto m = scene::camera_matrices(camera, static_cast<float>(width) / static_cast<float>(height));
  if (!m) return m.error();
  // view_from_world = [R | -R eye] with R orthonormal, so world_from_view = [R^T | eye]
  // exactly (a general inverse loses accuracy, or refuses, at huge scene scales).
  CameraRays c;
  const Mat4& v = m->view_from_world;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c.world_from_view.m[i][j] = v.m[j][i];
  c.world_from_view.m[0][3] = camera.eye.x;
  c.world_from_view.m[1][3] = camera.eye.y;
  c.world_from_view.m[2][3] = camera.eye.z;
  c.x_scale = 1.0f / m->clip_from_view.m[0][0];
  c.y_scale = 1.0f / m->clip_from_view.m[1][1];
  c.near = camera.near;
  c.far = camera.far;
  c.orthographic = camera.projection == scene::Projection::Orthographic;
  c.width = static_cast<float>(width);
  c.height = static_cast<float>(height);
  return c;
}

Ray camera_ray(const CameraRays& c, float wx, float wy) {
  const float nx = 2 * wx / c.width - 1, ny = 2 * wy / c.height - 1;
  Ray r;
  if (c.orthographic) {
    r.o = transform_point(c.world_from_view, {nx * c.x_scale, ny * c.y_scale, -c.near});
    r.d = normalize(transform_vector(c.world_from_view, {0, 0, -1}));
    r.t_max = c.far - c.near;
  } else {
    const Vec3 d_view{nx * c.x_scale, ny * c.y_scale, -1};
    r.o = transform_point(c.world_from_view, d_view * c.near);
    r.d = normalize(transform_vector(c.world_from_view, d_view));
    r.t_max = (c.far - c.near) * length(d_view);
  }
  return r;
}

}  // namespace candela::trace
