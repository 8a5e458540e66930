// Triangulation of one OBJ polygon (a face of 4 to 255 corners; triangles pass through as
// they are). In: the face's corner indices (already checked against the attribute arrays) and
// the positions. Out: three corners per triangle appended to `out`, corners of the face only,
// counter-clockwise around the face's Newell normal as the face itself runs.
// - A strictly convex face (every turn the same way, turning once) is fanned from its first
//   corner, as exporters mean it and as before (so convex models load unchanged).
// - Any other face is projected onto the plane of its Newell normal (the best-fit plane's
//   normal, Newell's method) and tessellated (scene/tessellate.h) under the nonzero rule, so a
//   concave face becomes triangles inside it. Repeated and collinear corners are allowed.
// - A face that crosses itself would need vertices the file does not have: it is dropped and
//   counted (SelfIntersecting), as is one the tessellator refuses and one whose Newell normal
//   cancels although its corners span an area (a symmetric bow-tie). A face on one line or
//   with non-finite coordinates is fanned: its triangles are degenerate and the pipeline drops
//   and counts them as it does for triangles.
#pragma once
#include <tiny_obj_loader.h>

#include <vector>

namespace candela::io::obj_detail {

enum class PolygonResult { Fanned, Tessellated, SelfIntersecting };

PolygonResult triangulate_polygon(const std::vector<tinyobj::real_t>& positions,
                                  const tinyobj::index_t* corners, size_t count,
                                  std::vector<tinyobj::index_t>& out);

}  // namespace candela::io::obj_detail
