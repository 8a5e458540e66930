// Stages 2 and 3: object culling (bounding sphere against the six frustum planes) and triangle
// culling (back faces by the sign of the snapped area; degenerate triangles always dropped).
#pragma once
#include <array>
#include <cstdint>

#include "core/bounds.h"
#include "core/mat4.h"
#include "raster/geometry/viewport.h"

namespace candela::raster {

// A plane n.p + d = 0 with |n| = 1; the inside is n.p + d >= 0.
struct Plane {
  Vec3 n;
  float d = 0;
};
using Frustum = std::array<Plane, 6>;  // left, right, bottom, top, near, far

// The six planes of the view volume of clip_from_space, in that space (Gribb and Hartmann).
Frustum frustum_planes(const Mat4& clip_from_space);

enum class Containment : uint8_t { Inside, Outside, Intersecting };
// Outside: entirely behind one plane. Inside: entirely in front of all six (its triangles skip
// clipping). Otherwise intersecting. A non-finite sphere is Intersecting (left to clipping).
Containment classify_sphere(const Frustum& frustum, const Sphere& s);

enum class CullMode : uint8_t { Back, Front, None };
enum class FrontFace : uint8_t { CounterClockwise, Clockwise };

enum class FaceResult : uint8_t { Front, Back, Culled, Degenerate };
// Twice the signed area of the snapped triangle in fixed point (positive: counter-clockwise in
// window coordinates, y up). Exact in 64-bit integers.
int64_t signed_area_fixed(const WindowPos& a, const WindowPos& b, const WindowPos& c);
// Degenerate when the snapped area is zero. Front/Back by the winding and front_face;
// Culled when that side is culled and the material is not two-sided.
FaceResult classify_face(const WindowPos& a, const WindowPos& b, const WindowPos& c, CullMode cull,
                         FrontFace front_face, bool two_sided);

}  // namespace candela::raster
