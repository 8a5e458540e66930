// Stage 1, modelling and viewing transforms per vertex, plus per-vertex lighting for Gouraud.
// In: a mesh and its instance's matrices. Out, per vertex and in arrays (structure of arrays,
// only what the draw needs): the clip-space position, the clip outcode, the varyings of its
// draw's layout (draw_state.h), the view-space position when flat shading needs it, and, when
// the vertex lies inside the view volume, its window position (divided, mapped and snapped once
// per vertex instead of once per triangle corner), and with additional clip planes the
// outcode against them.
#pragma once
#include <span>
#include <vector>

#include "core/mat4.h"
#include "parallel/parallel_for.h"
#include "raster/draw_state.h"
#include "raster/geometry/clip.h"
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
  UserClipPlanes user_planes{};  // the draw's additional clip planes, in clip space
};

// Outcode bit (beside the six of clip.h) of a vertex inside the view volume whose window
// position is unusable (not finite): its triangles go the clipper's way, which drops them.
constexpr uint8_t kClipNoWindow = 1 << 6;

struct TransformedVertices {
  int num_varyings = 0;
  std::vector<Vec4> clip;
  std::vector<uint8_t> outcode;       // clip_outcode of clip[i], or kClipNoWindow
  std::vector<uint8_t> user_outcode;  // user_clip_outcode of clip[i]; empty without planes
  std::vector<WindowPos> window;      // valid where outcode[i] == 0
  std::vector<float> var;             // num_varyings per vertex
  std::vector<Vec3> p_view;           // flat shading only (the face colour is lit per triangle)
  const float* varyings(size_t i) const { return var.data() + i * size_t(num_varyings); }
};

void transform_vertices(const scene::Mesh& mesh, const VertexTransformInput& in,
                        parallel::Executor& executor, TransformedVertices& out);

// The direction toward the eye at view-space point p.
inline Vec3 view_direction(Vec3 p_view, bool orthographic) {
  return orthographic ? Vec3{0, 0, 1} : normalize(-p_view);
}

}  // namespace candela::raster
