// One chunk of primitive assembly (see assemble.h). The flat face colour replaces the colour
// varying of the triangle's three corners; clipped triangles carry full ClipVertex copies, the
// rest read the vertex stage's arrays in place.
#include "raster/geometry/assemble.h"

#include <algorithm>

#include "raster/fragment/shade.h"
#include "raster/geometry/clip.h"

namespace candela::raster {
namespace {

// Culls, orients, sets up one window-space triangle (corners and their varyings) into out.
void emit(const AssemblyInput& in, uint32_t primitive, const WindowPos& a, const float* va,
          const WindowPos& b, const float* vb, const WindowPos& c, const float* vc,
          GeometryChunk& out) {
  RasterStats& stats = out.stats;
  const DrawState& draw = in.draw;
  const FaceResult face = classify_face(a, b, c, in.cull, in.front_face, draw.material->two_sided);
  if (face == FaceResult::Degenerate) {
    ++stats.triangles_degenerate;
    return;
  }
  if (face == FaceResult::Culled) {
    ++stats.triangles_culled;
    return;
  }
  // Setup wants counter-clockwise corners: reverse clockwise ones (same pixels, same rule).
  const bool ccw = signed_area_fixed(a, b, c) > 0;
  // Blended triangles wait for the opaque pass, except under the painter's algorithm, which
  // sorts everything together anyway.
  const bool deferred = in.painter || draw.blend;
  std::vector<TriangleSetup>& list = deferred ? out.deferred : out.setups;
  TriangleSetup& t = list.emplace_back();
  if (!setup_triangle(a, va, ccw ? b : c, ccw ? vb : vc, ccw ? c : b, ccw ? vc : vb,
                      draw.num_varyings, in.viewport, t, in.margin)) {
    list.pop_back();
    return;
  }
  t.draw = in.draw_index;
  t.primitive = primitive;
  if (const int at = draw.layout.position; at >= 0 && in.exact_depth) {
    const auto p = [&](const float* v) { return Vec3{v[at], v[at + 1], v[at + 2]}; };
    const Vec3 n = normalize(cross(p(vb) - p(va), p(vc) - p(va)));
    t.view_normal = n;
    t.view_d = dot(n, p(va));
  }
  t.front_facing = face == FaceResult::Front;
  ++stats.triangles_rasterized;
  if (in.debug && covers(t, in.debug->x, in.debug->y))
    out.covering.push_back({draw.node, draw.material_index, primitive,
                            eval_plane(t.z, t, in.debug->x, in.debug->y), t.front_facing,
                            draw.blend});
  if (deferred) out.deferred_keys.push_back(a.z + b.z + c.z);
}

}  // namespace

void assemble_chunk(const AssemblyInput& in, size_t first, size_t last, GeometryChunk& out) {
  out.setups.clear();
  out.deferred.clear();
  out.deferred_keys.clear();
  out.covering.clear();
  out.stats = RasterStats{};
  RasterStats& stats = out.stats;
  const TransformedVertices& tv = in.tv;
  const bool flat_shaded = in.draw.shading == scene::ShadingMode::Flat;
  const int nv = in.draw.num_varyings;
  const int color = in.draw.layout.color;
  const size_t nvert = in.mesh.vertex_count();
  const uint32_t* indices = in.mesh.indices.data();
  ClippedPolygon poly;
  WindowVertex win[kMaxClippedVertices];
  float face_var[3][kMaxVaryings];  // flat shading: the corners' varyings with the face colour
  for (size_t tri = first; tri < last; ++tri) {
    ++stats.triangles_submitted;
    const auto primitive = static_cast<uint32_t>(tri);
    const uint32_t i[3] = {indices[3 * tri], indices[3 * tri + 1], indices[3 * tri + 2]};
    if (i[0] >= nvert || i[1] >= nvert || i[2] >= nvert || !is_finite(tv.clip[i[0]]) ||
        !is_finite(tv.clip[i[1]]) || !is_finite(tv.clip[i[2]])) {
      ++stats.triangles_invalid;
      continue;
    }
    const uint8_t oc[3] = {tv.outcode[i[0]], tv.outcode[i[1]], tv.outcode[i[2]]};
    uint8_t uc[3] = {0, 0, 0};  // outside which additional planes
    if (!tv.user_outcode.empty())
      uc[0] = tv.user_outcode[i[0]], uc[1] = tv.user_outcode[i[1]], uc[2] = tv.user_outcode[i[2]];
    if ((oc[0] & oc[1] & oc[2] & kClipAll) || (uc[0] & uc[1] & uc[2])) {  // all outside one plane
      ++stats.triangles_clip_rejected;
      continue;
    }
    const float* var[3] = {tv.varyings(i[0]), tv.varyings(i[1]), tv.varyings(i[2])};
    if (flat_shaded) {
      // The vertex stage left each corner's base colour in the colour varying; a face takes
      // their mean.
      const auto base_of = [&](int k) {
        return Color{var[k][color], var[k][color + 1], var[k][color + 2]};
      };
      const Color base = (base_of(0) + base_of(1) + base_of(2)) / 3.0f;
      const Color face = flat_face_color(in.draw, tv.p_view[i[0]], tv.p_view[i[1]], tv.p_view[i[2]],
                                         base, in.lights, in.ambient);
      for (int k = 0; k < 3; ++k) {
        std::copy(var[k], var[k] + nv, face_var[k]);
        face_var[k][color] = face.x, face_var[k][color + 1] = face.y;
        face_var[k][color + 2] = face.z;
        var[k] = face_var[k];
      }
    }
    if ((oc[0] | oc[1] | oc[2] | uc[0] | uc[1] | uc[2]) == 0) {
      emit(in, primitive, tv.window[i[0]], var[0], tv.window[i[1]], var[1], tv.window[i[2]], var[2],
           out);
      continue;
    }
    ++stats.triangles_clipped;
    ClipVertex cv[3];
    for (int k = 0; k < 3; ++k) {
      cv[k].pos = tv.clip[i[k]];
      std::copy(var[k], var[k] + nv, cv[k].var);
    }
    clip_triangle(cv[0], cv[1], cv[2], nv, (oc[0] | oc[1] | oc[2]) & kClipAll, in.user_planes,
                  uc[0] | uc[1] | uc[2], poly);
    if (poly.count < 3) {
      ++stats.triangles_clip_rejected;
      continue;
    }
    bool ok = true;
    for (int k = 0; k < poly.count && ok; ++k) ok = to_window(poly.v[k], in.viewport, nv, win[k]);
    if (!ok) {
      ++stats.triangles_invalid;
      continue;
    }
    stats.triangles_from_clipping += static_cast<size_t>(poly.count - 2);
    for (int k = 1; k + 1 < poly.count; ++k)
      emit(in, primitive, win[0], win[0].var, win[k], win[k].var, win[k + 1], win[k + 1].var, out);
  }
  stats.tile_bins += bin_triangles(out.setups, in.tiles_x, in.tiles_y, out.bins);
}

}  // namespace candela::raster
