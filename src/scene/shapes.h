// Built-in shapes in object space, centred on the origin, counter-clockwise front faces seen
// from outside, with normals and texture coordinates. The cube is the 8-vertex, 12-triangle
// indexed cube of the lecture notes (shared corners, so its normals are corner averages).
#pragma once
#include "scene/scene.h"

namespace candela::scene {

Mesh make_cube(float size = 1);  // [-size/2, size/2]^3
Mesh make_uv_sphere(float radius = 1, int segments = 32, int rings = 16);
Mesh make_plane(float size_x = 1, float size_z = 1, int divisions = 1);  // in y = 0, facing +y
Mesh make_disk(float radius = 0.5f, int segments = 64);  // a fan in y = 0, facing +y
Mesh make_cylinder(float radius = 0.5f, float height = 1, int segments = 32);  // axis y, capped
Mesh make_cone(float radius = 0.5f, float height = 1, int segments = 32);      // apex at +h/2
Mesh make_torus(float major_radius = 1, float minor_radius = 0.25f, int major_segments = 48,
                int minor_segments = 24);  // around the y axis

// Fills mesh.normals by area-weighted averaging of face normals (for meshes loaded without).
void compute_vertex_normals(Mesh& mesh);

}  // namespace candela::scene
