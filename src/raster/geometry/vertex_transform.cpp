// Vertex processing: p_clip = clip_from_object * p, n_view = normal matrix * n, and for
// Gouraud the Phong model evaluated at the vertex. Vertices are independent, so the loop runs
// in parallel chunks with results in per-vertex slots (deterministic for any thread count).
#include "raster/geometry/vertex_transform.h"

namespace candela::raster {

void transform_vertices(const scene::Mesh& mesh, const VertexTransformInput& in,
                        parallel::Executor& executor, TransformedVertices& out) {
  const size_t n = mesh.positions.size();
  out.clip.resize(n);
  out.outcode.resize(n);
  out.p_view.resize(n);
  out.window.resize(n);
  out.window_ok.resize(n);
  const DrawState& draw = *in.draw;
  const scene::Material& mat = *draw.material;
  const bool has_normals = mesh.normals.size() == n;
  const bool has_colors = mesh.colors.size() == n;

  executor.parallel_for(n, 4096, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const Vec3 p = mesh.positions[i];
      ClipVertex& cv = out.clip[i];
      cv.pos = in.clip_from_object * Vec4{p.x, p.y, p.z, 1};
      const Vec3 p_view = transform_point(in.view_from_object, p);
      out.p_view[i] = p_view;
      const Color base = has_colors ? mat.color * mesh.colors[i] : mat.color;
      // A missing or zero-length normal faces the viewer rather than shading black.
      Vec3 n_view = has_normals ? normalize(transform_vector(in.normal_view_from_object, mesh.normals[i]))
                                : Vec3{};
      if (!(dot(n_view, n_view) > 0.5f)) n_view = view_direction(p_view, draw.orthographic);
      switch (draw.shading) {
        case scene::ShadingMode::Unlit:
        case scene::ShadingMode::Flat:  // replaced by the face colour during assembly
          cv.var[0] = base.x, cv.var[1] = base.y, cv.var[2] = base.z;
          break;
        case scene::ShadingMode::Gouraud: {
          const Vec3 v = view_direction(p_view, draw.orthographic);
          // A vertex has no face to ask, so two-sided materials light the side facing the eye.
          if (mat.two_sided && dot(n_view, v) < 0) n_view = -n_view;
          const Color c = shading::phong(mat, base, p_view, n_view, v, in.lights, in.ambient);
          cv.var[0] = c.x, cv.var[1] = c.y, cv.var[2] = c.z;
          break;
        }
        case scene::ShadingMode::Phong:
          cv.var[0] = p_view.x, cv.var[1] = p_view.y, cv.var[2] = p_view.z;
          cv.var[3] = n_view.x, cv.var[4] = n_view.y, cv.var[5] = n_view.z;
          cv.var[6] = base.x, cv.var[7] = base.y, cv.var[8] = base.z;
          break;
      }
      const uint8_t oc = clip_outcode(cv.pos);
      out.outcode[i] = oc;
      out.window_ok[i] = oc == 0 && to_window(cv, in.viewport, draw.num_varyings, out.window[i]);
    }
  });
}

}  // namespace candela::raster
