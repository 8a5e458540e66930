// Median-split photon kd-tree and its k-nearest query (see photon_kdtree.h).
#include "light/photon_kdtree.h"

#include <algorithm>

namespace candela::light {
namespace {

void build(std::vector<Photon>& ph, std::vector<uint8_t>& axis, size_t lo, size_t hi) {
  if (hi - lo < 1) return;
  Vec3 mn = ph[lo].p, mx = ph[lo].p;
  for (size_t i = lo + 1; i < hi; ++i)
    for (int a = 0; a < 3; ++a)
      mn[a] = std::min(mn[a], ph[i].p[a]), mx[a] = std::max(mx[a], ph[i].p[a]);
  const Vec3 ext = mx - mn;
  const uint8_t ax = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
  const size_t mid = lo + (hi - lo) / 2;
  std::nth_element(ph.begin() + static_cast<std::ptrdiff_t>(lo),
                   ph.begin() + static_cast<std::ptrdiff_t>(mid),
                   ph.begin() + static_cast<std::ptrdiff_t>(hi),
                   [ax](const Photon& a, const Photon& b) { return a.p[ax] < b.p[ax]; });
  axis[mid] = ax;
  build(ph, axis, lo, mid);
  build(ph, axis, mid + 1, hi);
}

struct Query {
  const PhotonKdTree& t;
  Vec3 p;
  size_t k;
  float max_d2;
  std::vector<PhotonNeighbour>& heap;
};

bool farther(const PhotonNeighbour& a, const PhotonNeighbour& b) {
  return a.d2 < b.d2;
}

void search(Query& q, size_t lo, size_t hi) {
  while (hi > lo) {
    const size_t mid = lo + (hi - lo) / 2;
    const Photon& ph = q.t.photons[mid];
    const uint8_t ax = q.t.axis[mid];
    const float delta = q.p[ax] - ph.p[ax];
    const Vec3 d = ph.p - q.p;
    const float d2 = dot(d, d);
    if (d2 < q.max_d2) {
      if (q.heap.size() < q.k) {
        q.heap.push_back({static_cast<uint32_t>(mid), d2});
        std::push_heap(q.heap.begin(), q.heap.end(), farther);
        if (q.heap.size() == q.k) q.max_d2 = q.heap.front().d2;
      } else {
        std::pop_heap(q.heap.begin(), q.heap.end(), farther);
        q.heap.back() = {static_cast<uint32_t>(mid), d2};
        std::push_heap(q.heap.begin(), q.heap.end(), farther);
        q.max_d2 = q.heap.front().d2;
      }
    }
    // Near side first (recursively), then the far side only if the splitting plane is close.
    const bool left_first = delta < 0;
    const size_t near_lo = left_first ? lo : mid + 1, near_hi = left_first ? mid : hi;
    const size_t far_lo = left_first ? mid + 1 : lo, far_hi = left_first ? hi : mid;
    search(q, near_lo, near_hi);
    if (delta * delta >= q.max_d2) return;
    lo = far_lo, hi = far_hi;
  }
}

}  // namespace

PhotonKdTree build_photon_kdtree(std::vector<Photon> photons) {
  PhotonKdTree t;
  t.axis.assign(photons.size(), 0);
  build(photons, t.axis, 0, photons.size());
  t.photons = std::move(photons);
  return t;
}

void nearest_photons(const PhotonKdTree& tree, Vec3 p, size_t k, float& max_d2,
                     std::vector<PhotonNeighbour>& out) {
  out.clear();
  if (k == 0 || tree.photons.empty()) return;
  Query q{tree, p, k, max_d2, out};
  search(q, 0, tree.photons.size());
  if (out.size() == k) max_d2 = q.max_d2;
}

}  // namespace candela::light
