// The rasterizer benchmark's workloads as scenes, shared by candela's side (raster_bench.cpp) and
// the llvmpipe peer (llvmpipe/llvmpipe_runner.cpp) so that both draw the same triangles with
// the same camera, light, colours and sizes:
//   mesh:  the Stanford bunny (optionally subdivided, each triangle into n^2), unit bounding
//          sphere, camera at distance 3, 40 deg fov, tilted 15 deg about x, turning 2 deg per
//          frame about y, one directional light, ambient 0.2 + diffuse, Gouraud, depth "less",
//          back faces culled.
//   fill:  16 full-screen layers of two vertex-coloured triangles, depth test on, drawn back to
//          front (every fragment written) or front to back (all but one layer rejected).
//   setup: 1,000,000 random counter-clockwise triangles of 1 to 4 pixels^2, random depth and
//          colours, orthographic.
//   helmet: DamagedHelmet.glb with all five maps, per-pixel Phong (candela only).
#pragma once
#include <functional>
#include <string>

#include "core/result.h"
#include "scene/scene.h"

namespace candela::bench {

struct RasterWorkload {
  std::string label;  // what the benchmark prints
  scene::Scene scene;
  size_t triangles = 0;
  double work_per_frame = 0;  // triangles (mesh, setup) or pixels (fill) per frame
  const char* rate_unit = "Mtris/s";
  // Moves the scene to frame `frame` (the mesh turns); nothing for static workloads.
  std::function<void(scene::Scene&, int frame)> animate = [](scene::Scene&, int) {};
};

enum class WorkloadKind { Mesh, FillBackToFront, FillFrontToBack, Setup, Helmet };

struct WorkloadOptions {
  int width = 1920, height = 1080;
  int subdivide = 1;     // mesh: each triangle split into subdivide^2
  std::string data_dir;  // holds meshes/stanford-bunny.obj, gltf/DamagedHelmet/
};

// Parses "mesh", "fill-btf", "fill-ftb", "setup", "helmet".
Result<WorkloadKind> parse_workload(const std::string& name);
const char* workload_name(WorkloadKind kind);

// Fails when the data the workload reads is missing.
Result<RasterWorkload> make_workload(WorkloadKind kind, const WorkloadOptions& options);

// Every triangle of the mesh split into n^2 by an n-step lattice, vertices on shared edges
// shared (so the mesh stays closed); positions, normals (renormalised), colours and uvs
// interpolated linearly.
scene::Mesh subdivide_mesh(const scene::Mesh& mesh, int n);

}  // namespace candela::bench
