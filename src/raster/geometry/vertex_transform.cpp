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
  const bool has_uvs = mesh.uvs.size() == n;

  executor.parallel_for(n, 4096, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const Vec3 p = mesh.positions[i];
      ClipVertex& cv = out.clip[i];
      cv.pos = in.clip_from_object * Vec4{p.x, p.y, p.z, 1};
      const Vec3 p_view = transform_point(in.view_from_object, p);
      out.p_view[i] = p_view;
      // With a checker the material's colours are chosen per pixel: carry the vertex colour.
      const Color material_color = draw.layout.object_position >= 0 ? Color{1, 1, 1} : mat.color;
      const Color base = has_colors ? material_color * mesh.colors[i] : material_color;
      // A missing or zero-length normal faces the viewer rather than shading black.
      Vec3 n_view = has_normals
                        ? normalize(transform_vector(in.normal_view_from_object, mesh.normals[i]))
                        : Vec3{};
      if (!(dot(n_view, n_view) > 0.5f)) n_view = view_direction(p_view, draw.orthographic);
      const VaryingLayout& l = draw.layout;
      const auto put = [&](int at, Vec3 v) {
        if (at >= 0) cv.var[at] = v.x, cv.var[at + 1] = v.y, cv.var[at + 2] = v.z;
      };
      put(l.position, p_view);
      put(l.normal, n_view);
      put(l.base, base);
      if (draw.shading == scene::ShadingMode::Gouraud) {
        const Vec3 v = view_direction(p_view, draw.orthographic);
        // A vertex has no face to ask, so two-sided materials light the side facing the eye.
        const Vec3 n_lit = mat.two_sided && dot(n_view, v) < 0 ? -n_view : n_view;
        put(l.color, shading::phong(draw.phong, base, p_view, n_lit, v, in.lights, in.ambient));
      } else {
        put(l.color, base);  // Unlit; Flat replaces it with the face colour during assembly
      }
      put(l.object_position, p);
      if (l.uv >= 0) {
        const Vec2 uv = has_uvs ? mesh.uvs[i] : Vec2{};
        cv.var[l.uv] = uv.x, cv.var[l.uv + 1] = uv.y;
      }
      const uint8_t oc = clip_outcode(cv.pos);
      out.outcode[i] = oc;
      out.window_ok[i] = oc == 0 && to_window(cv, in.viewport, draw.num_varyings, out.window[i]);
    }
  });
}

}  // namespace candela::raster
