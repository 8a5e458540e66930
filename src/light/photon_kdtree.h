// A kd-tree of photons for k-nearest-neighbour queries (Jensen 2001, "Realistic Image Synthesis
// Using Photon Mapping", section 6.3; Bentley 1975). In: photons (position, incoming direction,
// power). Out: the photons reordered into a left-balanced implicit tree (the median of each range
// on the axis of its largest extent is the node; children are the two halves), and the k nearest
// photons of a point within a maximum radius, found with a bounded max-heap.
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec.h"

namespace candela::light {

struct Photon {
  Vec3 p;
  Vec3 wi;      // unit, pointing back toward where the photon came from
  Color power;  // flux, already divided by the number of emitted photons
};

struct PhotonKdTree {
  std::vector<Photon> photons;  // in tree order
  std::vector<uint8_t> axis;    // split axis of the node at each index
  size_t size() const { return photons.size(); }
};

PhotonKdTree build_photon_kdtree(std::vector<Photon> photons);

struct PhotonNeighbour {
  uint32_t index;
  float d2;
};
// Up to k photons nearest to p with squared distance below max_d2, in no particular order
// (`out` is cleared first; the largest d2 found is returned through max_d2 when k were found).
void nearest_photons(const PhotonKdTree& tree, Vec3 p, size_t k, float& max_d2,
                     std::vector<PhotonNeighbour>& out);

}  // namespace candela::light
