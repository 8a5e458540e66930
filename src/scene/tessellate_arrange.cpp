// The arrangement pass of the tessellator (tessellate_arrange.h). Points equal in both
// coordinates are one vertex (-0 and +0 alike). Rounds of splitting: every pair of edges whose
// y and x extents overlap is tested with orientation predicates; an end point lying on the
// other edge splits it there (touching, T-junctions, collinear overlaps: no new point), a
// proper crossing splits both at one new vertex computed in double from the edge whose end
// points come first. A rounded crossing can fall a rounding error off its edges and so cross
// a third, nearly concurrent edge; the next round splits that, and the pass ends when a round
// splits nothing (after kMaxSplitRounds rounds it gives up with an Error). Then equal edges
// merge, summing their windings, and edges whose windings sum to 0 are removed.
#include "scene/tessellate_arrange.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>
#include <unordered_map>

#include "scene/tessellate.h"

namespace candela::scene::tess {
namespace {

// Each round after the first only sees what rounding made of the previous one; real input
// settles in one or two.
constexpr int kMaxSplitRounds = 8;

struct PointKey {
  uint64_t x, y;
  bool operator==(const PointKey&) const = default;
};
struct PointHash {
  size_t operator()(const PointKey& k) const {
    const uint64_t h = (k.x * 0x9E3779B97F4A7C15ull) ^ (k.y + 0x632BE59BD9B4E019ull + (k.x >> 7));
    return static_cast<size_t>(h ^ (h >> 31));
  }
};

class Points {
 public:
  explicit Points(Arrangement& a) : a_(a) {}
  uint32_t add(Vec2d p, int64_t source) {
    // + 0.0 turns -0 into +0, so both spell one key.
    const PointKey key{std::bit_cast<uint64_t>(p.x + 0.0), std::bit_cast<uint64_t>(p.y + 0.0)};
    auto [it, inserted] = index_.try_emplace(key, static_cast<uint32_t>(a_.points.size()));
    if (inserted) {
      a_.points.push_back({p.x + 0.0, p.y + 0.0});
      a_.source.push_back(source);
    }
    return it->second;
  }

 private:
  Arrangement& a_;
  std::unordered_map<PointKey, uint32_t, PointHash> index_;
};

struct Segment {
  uint32_t a, b;  // as the contour runs
};

struct Split {
  uint32_t segment, point;
};

int sign(double v) {
  return (v > 0) - (v < 0);
}

// Whether p, known to be on the line through a and b, lies strictly between them.
bool strictly_inside(Vec2d a, Vec2d b, Vec2d p) {
  const double t = dot(p - a, b - a);
  return p != a && p != b && t > 0 && t < dot(b - a, b - a);
}

// The splits the pair (s, t) needs (see the file comment).
void test_pair(const std::vector<Segment>& segs, uint32_t s, uint32_t t, Points& points,
               Arrangement& arr, std::vector<Split>& splits) {
  const Segment e = segs[s], f = segs[t];
  const Vec2d A = arr.points[e.a], B = arr.points[e.b], C = arr.points[f.a], D = arr.points[f.b];
  const int o1 = sign(orient2d(A, B, C)), o2 = sign(orient2d(A, B, D));
  if (o1 * o2 > 0) return;
  const int o3 = sign(orient2d(C, D, A)), o4 = sign(orient2d(C, D, B));
  if (o3 * o4 > 0) return;
  if (o1 == 0 && o2 == 0) {  // collinear: each splits the other at its end points inside it
    if (strictly_inside(A, B, C)) splits.push_back({s, f.a});
    if (strictly_inside(A, B, D)) splits.push_back({s, f.b});
    if (strictly_inside(C, D, A)) splits.push_back({t, e.a});
    if (strictly_inside(C, D, B)) splits.push_back({t, e.b});
    return;
  }
  if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) {  // an end point on the other edge
    if (o1 == 0 && strictly_inside(A, B, C)) splits.push_back({s, f.a});
    if (o2 == 0 && strictly_inside(A, B, D)) splits.push_back({s, f.b});
    if (o3 == 0 && strictly_inside(C, D, A)) splits.push_back({t, e.a});
    if (o4 == 0 && strictly_inside(C, D, B)) splits.push_back({t, e.b});
    return;
  }
  // A proper crossing. Computed from the edge whose lower end point comes first, so that the
  // result does not depend on the order the pair was met in.
  Vec2d P = A, Q = B, R = C, S = D;
  if (sweep_before(std::min(C, D, sweep_before), std::min(A, B, sweep_before))) {
    std::swap(P, R);
    std::swap(Q, S);
  }
  const Vec2d d1 = Q - P, d2 = S - R;
  const double u = std::clamp(cross(R - P, d2) / cross(d1, d2), 0.0, 1.0);
  const Vec2d x = P + d1 * u;
  const size_t before = arr.points.size();
  const uint32_t k = points.add(x, -1);
  if (arr.points.size() > before) ++arr.crossings;
  if (k != e.a && k != e.b) splits.push_back({s, k});
  if (k != f.a && k != f.b) splits.push_back({t, k});
}

// One round: returns whether anything was split.
bool split_round(std::vector<Segment>& segs, Points& points, Arrangement& arr) {
  const size_t n = segs.size();
  std::vector<double> y0(n), y1(n);
  std::vector<uint32_t> order(n);
  for (uint32_t i = 0; i < n; ++i) {
    y0[i] = std::min(arr.points[segs[i].a].y, arr.points[segs[i].b].y);
    y1[i] = std::max(arr.points[segs[i].a].y, arr.points[segs[i].b].y);
    order[i] = i;
  }
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return y0[a] < y0[b]; });
  std::vector<Split> splits;
  for (size_t i = 0; i < n; ++i) {
    const uint32_t s = order[i];
    const Vec2d a = arr.points[segs[s].a], b = arr.points[segs[s].b];
    const double x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x);
    for (size_t j = i + 1; j < n && y0[order[j]] <= y1[s]; ++j) {
      const uint32_t t = order[j];
      const Vec2d c = arr.points[segs[t].a], d = arr.points[segs[t].b];
      if (std::max(c.x, d.x) < x0 || std::min(c.x, d.x) > x1) continue;
      test_pair(segs, s, t, points, arr, splits);
    }
  }
  if (splits.empty()) return false;
  // Each split segment becomes the chain of its split points in order along it.
  std::sort(splits.begin(), splits.end(), [&](const Split& l, const Split& r) {
    if (l.segment != r.segment) return l.segment < r.segment;
    const Segment& g = segs[l.segment];
    const Vec2d a = arr.points[g.a], dir = arr.points[g.b] - a;
    return dot(arr.points[l.point] - a, dir) < dot(arr.points[r.point] - a, dir);
  });
  for (size_t i = 0; i < splits.size();) {
    const uint32_t s = splits[i].segment;
    const uint32_t end = segs[s].b;
    uint32_t from = segs[s].a;
    bool first = true;
    for (; i < splits.size() && splits[i].segment == s; ++i) {
      const uint32_t p = splits[i].point;
      if (p == from) continue;
      if (first) {
        segs[s].b = p;
        first = false;
      } else {
        segs.push_back({from, p});
      }
      from = p;
    }
    if (from != end) segs.push_back({from, end});
  }
  return true;
}

}  // namespace

Result<Arrangement> arrange(std::span<const std::vector<Vec2d>> contours, size_t max_points) {
  Arrangement arr;
  size_t total = 0;
  for (const auto& c : contours) total += c.size();
  if (total > max_points)
    return Error{"", 0,
                 "polygon of " + std::to_string(total) + " points: more than the tessellator's " +
                     std::to_string(max_points)};
  Points points(arr);
  std::vector<Segment> segs;
  std::vector<uint32_t> ring;
  int64_t input = 0;
  for (const auto& c : contours) {
    const int64_t first_input = input;
    input += static_cast<int64_t>(c.size());
    const bool usable = std::all_of(c.begin(), c.end(), [](Vec2d p) {
      return std::fabs(p.x) <= kMaxTessellateCoordinate &&
             std::fabs(p.y) <= kMaxTessellateCoordinate;  // false for NaN too
    });
    if (!usable) {
      ++arr.contours_dropped;
      continue;
    }
    ring.clear();
    for (size_t k = 0; k < c.size(); ++k)
      ring.push_back(points.add(c[k], first_input + static_cast<int64_t>(k)));
    for (size_t k = 0; k < ring.size(); ++k) {
      const uint32_t a = ring[k], b = ring[k + 1 == ring.size() ? 0 : k + 1];
      if (a != b) segs.push_back({a, b});
    }
  }
  int round = 0;
  while (split_round(segs, points, arr))
    if (++round == kMaxSplitRounds)
      return Error{"", 0,
                   "polygon edges still cross after " + std::to_string(kMaxSplitRounds) +
                       " rounds of splitting (nearly concurrent edges)"};
  // Merge equal edges, oriented top to bottom.
  std::unordered_map<uint64_t, int> winding;
  std::vector<uint64_t> keys;
  for (const Segment& s : segs) {
    const bool down = sweep_before(arr.points[s.a], arr.points[s.b]);
    const uint32_t top = down ? s.a : s.b, bottom = down ? s.b : s.a;
    const uint64_t key = (uint64_t(top) << 32) | bottom;
    auto [it, inserted] = winding.try_emplace(key, 0);
    if (inserted) keys.push_back(key);
    it->second += down ? 1 : -1;
  }
  for (uint64_t key : keys)
    if (const int w = winding[key]; w != 0)
      arr.edges.push_back({uint32_t(key >> 32), uint32_t(key & 0xffffffffu), w});
  return arr;
}

}  // namespace candela::scene::tess
