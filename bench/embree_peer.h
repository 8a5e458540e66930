// Embree 3 (Debian's libembree-dev) as the ray tracer's benchmark peer: the same mesh built at
// RTC_BUILD_QUALITY_MEDIUM with Embree's default (non-robust) scene flags, and the same rays as
// ray_bench.h: the primary rays one at a time (rtcIntersect1) and in 4x4-pixel packets
// (rtcIntersect16, coherent context), and the incoherent rays of each hit pixel as one packet of
// eight (rtcOccluded8) and one at a time (rtcOccluded1). Embree is a peer and a test oracle only:
// nothing outside bench/ links it, and it is compiled in only when CMake finds it
// (embree_absent.cpp otherwise; embree_present() then says false).
#pragma once
#include <memory>

#include "parallel/parallel_for.h"
#include "ray_bench.h"
#include "scene/scene.h"

namespace candela::bench {

bool embree_present();

// A device with `threads` build threads and the committed scene of one mesh.
struct EmbreeMesh;
struct EmbreeMeshDelete {
  void operator()(EmbreeMesh* m) const;
};
using EmbreeMeshPtr = std::unique_ptr<EmbreeMesh, EmbreeMeshDelete>;

// The mesh's triangles with indices in range (Embree drops degenerate ones itself); build_ms
// times scene, geometry, buffer copies and commit, as build_mesh_accel's time covers validation,
// copies and build. Null without Embree.
EmbreeMeshPtr embree_build(const scene::Mesh& mesh, int threads, double* build_ms);
// Rebuilds the scene (a fresh scene on the same device) and returns the time in ms.
double embree_rebuild(EmbreeMesh& m, const scene::Mesh& mesh);

RayBenchResult embree_primary1(const EmbreeMesh& m, const BenchCamera& c, parallel::Executor& ex);
RayBenchResult embree_primary16(const EmbreeMesh& m, const BenchCamera& c, parallel::Executor& ex);
RayBenchResult embree_occluded8(const EmbreeMesh& m, const PrimaryHits& hits, AoRange range,
                                parallel::Executor& ex);
RayBenchResult embree_occluded1(const EmbreeMesh& m, const PrimaryHits& hits, AoRange range,
                                parallel::Executor& ex);

}  // namespace candela::bench
