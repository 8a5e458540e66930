// Vertex processing: p_clip = clip_from_object * p, and as the layout asks n_view = normal
// matrix * n, p_view, and for Gouraud the Phong model evaluated at the vertex. Vertices are
// independent, so the loop runs in parallel chunks with results in per-vertex slots
// (deterministic for any thread count). Arrays keep their capacity across frames.
#include "raster/geometry/vertex_transform.h"

namespace candela::raster {

void transform_vertices(const scene::Mesh& mesh, const VertexTransformInput& in,
                        parallel::Executor& executor, TransformedVertices& out) {
  const size_t n = mesh.positions.size();
  const DrawState& draw = *in.draw;
  const VaryingLayout& l = draw.layout;
  const int nv = draw.num_varyings;
  const bool gouraud = draw.shading == scene::ShadingMode::Gouraud;
  const bool flat = draw.shading == scene::ShadingMode::Flat;
  out.num_varyings = nv;
  out.clip.resize(n);
  out.outcode.resize(n);
  out.window.resize(n);
  out.var.resize(n * size_t(nv));
  out.p_view.resize(flat ? n : 0);
  const bool user_planes = in.user_planes.count > 0;
  out.user_outcode.resize(user_planes ? n : 0);
  const scene::Material& mat = *draw.material;
  const bool has_normals = mesh.normals.size() == n;
  const bool has_colors = mesh.colors.size() == n;
  const bool has_uvs = mesh.uvs.size() == n;
  const bool wants_normal = gouraud || l.normal >= 0;
  const bool wants_view = wants_normal || flat || l.position >= 0;
  // With a checker the material's colours are chosen per pixel: carry the vertex colour.
  const Color material_color = l.object_position >= 0 ? Color{1, 1, 1} : mat.color;

  executor.parallel_for(n, 4096, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const Vec3 p = mesh.positions[i];
      const Vec4 clip = in.clip_from_object * Vec4{p.x, p.y, p.z, 1};
      out.clip[i] = clip;
      float* var = out.var.data() + i * size_t(nv);
      const auto put = [&](int at, Vec3 v) {
        if (at >= 0) var[at] = v.x, var[at + 1] = v.y, var[at + 2] = v.z;
      };
      const Color base = has_colors ? material_color * mesh.colors[i] : material_color;
      if (wants_view) {
        const Vec3 p_view = transform_point(in.view_from_object, p);
        if (flat) out.p_view[i] = p_view;
        put(l.position, p_view);
        if (wants_normal) {
          // A missing or zero-length normal faces the viewer rather than shading black.
          Vec3 n_view =
              has_normals ? normalize(transform_vector(in.normal_view_from_object, mesh.normals[i]))
                          : Vec3{};
          if (!(dot(n_view, n_view) > 0.5f)) n_view = view_direction(p_view, draw.orthographic);
          put(l.normal, n_view);
          if (gouraud) {
            const Vec3 v = view_direction(p_view, draw.orthographic);
            // A vertex has no face to ask, so two-sided materials light the side facing the eye.
            const Vec3 n_lit = mat.two_sided && dot(n_view, v) < 0 ? -n_view : n_view;
            put(l.color, lit_color(draw, base, p_view, n_lit, v, in.lights, in.ambient));
          }
        }
      }
      if (!gouraud) put(l.color, base);  // Unlit; Flat replaces it with the face colour later
      put(l.base, base);
      put(l.object_position, p);
      if (l.uv >= 0) {
        const Vec2 uv = has_uvs ? mesh.uvs[i] : Vec2{};
        var[l.uv] = uv.x, var[l.uv + 1] = uv.y;
      }
      uint8_t oc = clip_outcode(clip);
      if (oc == 0 && !to_window(clip, in.viewport, out.window[i])) oc = kClipNoWindow;
      out.outcode[i] = oc;
      if (user_planes) out.user_outcode[i] = user_clip_outcode(in.user_planes, clip);
    }
  });
}

}  // namespace candela::raster
