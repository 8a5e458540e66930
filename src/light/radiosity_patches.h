// Patch subdivision for radiosity (Cohen and Greenberg 1985, section 2; Cohen and Wallace 1993,
// "Radiosity and Realistic Image Synthesis", chapter 8, uniform meshing). In: a Scene and a
// maximum patch area (world units squared). Out: every triangle of every instance, in world
// space, split into n x n similar sub-triangles with n = ceil(sqrt(area / max_area)), so every
// patch has area <= max_area; each patch carries its material's diffuse reflectance (color) and
// emitted radiance (emissive). Vertices are welded per surface (one instance) where they share a
// position and a normal, so radiosities can be averaged to vertices (Gouraud display) without
// bleeding across walls that meet at a corner. Specular, glass and textures are ignored:
// radiosity is diffuse only.
#pragma once
#include <cstdint>
#include <vector>

#include "core/result.h"
#include "core/vec.h"
#include "scene/scene.h"

namespace candela::light {

struct Patch {
  Vec3 p[3];            // world space, counter-clockwise seen from the front
  Vec3 centre, normal;  // centroid, unit face normal
  float area = 0;
  Color reflectance;          // diffuse albedo (material.color, clamped to [0, 1))
  Color emission;             // emitted radiance (material.emissive), front side only
  uint32_t surface = 0;       // index into PatchMesh::surfaces
  uint32_t v[3] = {0, 0, 0};  // welded vertex indices within the surface
};

// One instance of the scene after subdivision: welded vertices and, in order, its patches
// (patch first_patch + k is triangle k of indices).
struct PatchSurface {
  scene::NodeId node = 0;
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<uint32_t> indices;  // three per patch
  uint32_t first_patch = 0;
};

struct PatchMesh {
  std::vector<Patch> patches;
  std::vector<PatchSurface> surfaces;
  float max_patch_area = 0;
  double total_area = 0;
};

// Refuses max_area <= 0 and subdivisions beyond kMaxPatches patches.
constexpr size_t kMaxPatches = size_t{1} << 20;
Result<PatchMesh> subdivide_patches(const scene::Scene& scene, float max_area);

}  // namespace candela::light
