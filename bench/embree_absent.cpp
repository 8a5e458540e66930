// Built when CMake finds no Embree: the peer is absent and the trace benchmark prints candela's
// figures alone (see embree_peer.h).
#include "embree_peer.h"

namespace candela::bench {

struct EmbreeMesh {};
void EmbreeMeshDelete::operator()(EmbreeMesh* m) const {
  delete m;
}
bool embree_present() {
  return false;
}
EmbreeMeshPtr embree_build(const scene::Mesh&, int, double*) {
  return nullptr;
}
double embree_rebuild(EmbreeMesh&, const scene::Mesh&) {
  return 0;
}
RayBenchResult embree_primary1(const EmbreeMesh&, const BenchCamera&, parallel::Executor&) {
  return {};
}
RayBenchResult embree_primary16(const EmbreeMesh&, const BenchCamera&, parallel::Executor&) {
  return {};
}
RayBenchResult embree_occluded8(const EmbreeMesh&, const PrimaryHits&, AoRange,
                                parallel::Executor&) {
  return {};
}
RayBenchResult embree_occluded1(const EmbreeMesh&, const PrimaryHits&, AoRange,
                                parallel::Executor&) {
  return {};
}

}  // namespace candela::bench
