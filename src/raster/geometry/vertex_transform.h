// Stage 1, modelling and viewing transforms per vertex, plus per-vertex lighting for Gouraud.
// In: a mesh and its instance's matrices. Out: per vertex, the clip-space position and the
// varyings of its draw's layout (draw_state.h), the clip outcode, the view-space position, and,
// when the vertex lies inside the view volume, its WindowVertex (divided, mapped and snapped
// once per vertex instead of once per triangle corner).
#pragma once
#include <span>
#include <vector>

#include "core/mat4.h"
#include "parallel/parallel_for.h"
#include "raster/draw_state.h"
#include "raster/geometry/viewport.h"
#include "shading/phong.h"

namespace candela::raster {

struct VertexTransformInput {
  Mat4 clip_from_object;
  Mat4 view_from_object;
  Mat4 normal_view_from_object;  // inverse transpose of view_from_object
  const DrawState* draw = nullptr;
  std::span<const shading::ShadingLight> lights;  // view space
  Color ambient;
  Viewport viewport;
};

struct TransformedVertices {
  std::vector<ClipVertex> clip;
  std::vector<uint8_t> outcode;  // clip_outcode of clip[i].pos
  std::vector<Vec3> p_view;
  std::vector<WindowVertex> window;  // valid where window_ok[i]
  std::vector<uint8_t> window_ok;
};

void transform_vertices(const scene::Mesh& mesh, const VertexTransformInput& in,
                        parallel::Executor& executor, TransformedVertices& out);

// The direction toward the eye at view-space point p.
inline Vec3 view_direction(Vec3 p_view, bool orthographic) {
  return orthographic ? Vec3{0, 0, 1} : normalize(-p_view);
}

}  // namespace candela::raster
