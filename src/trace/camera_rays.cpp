// Primary rays: the inverse of the rasterizer's projection (see camera_rays.h). NDC
// x = 2 wx / W - 1 and y = 2 wy / H - 1 map back to a view-space ray through scene::view_ray,
// then to world space through the inverse of view_from_world.
#include "trace/camera_rays.h"

namespace candela::trace {

Result<CameraRays> make_camera_rays(const scene::Camera& camera, int width, int height) {
  if (width < 1 || height < 1) return Error{"", 0, "image size must be positive"};
  auto m = scene::camera_matrices(camera, static_cast<float>(width) / static_cast<float>(height));
  if (!m) return m.error();
  // view_from_world = [R | -R eye] with R orthonormal, so world_from_view = [R^T | eye]
  // exactly (a general inverse loses accuracy, or refuses, at huge scene scales).
  CameraRays c;
  const Mat4& v = m->view_from_world;
  c.view_from_world = v;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c.world_from_view.m[i][j] = v.m[j][i];
  c.world_from_view.m[0][3] = camera.eye.x;
  c.world_from_view.m[1][3] = camera.eye.y;
  c.world_from_view.m[2][3] = camera.eye.z;
  c.orthographic = camera.projection == scene::Projection::Orthographic;
  c.rays = scene::make_view_rays(m->clip_from_view, c.orthographic);
  c.width = static_cast<float>(width);
  c.height = static_cast<float>(height);
  return c;
}

Ray camera_ray(const CameraRays& c, float wx, float wy) {
  const float nx = 2 * wx / c.width - 1, ny = 2 * wy / c.height - 1;
  Vec3 o, d;
  scene::view_ray(c.rays, nx, ny, o, d);
  Ray r;
  r.o = transform_point(c.world_from_view, o);
  r.d = normalize(transform_vector(c.world_from_view, d));
  r.t_max = kInfinity;
  return r;
}

}  // namespace candela::trace
