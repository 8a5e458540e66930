// SAH kd-tree construction (see kd_tree.h). Each node: for the three axes, the references'
// (clipped) box bounds sorted as start, end and planar events; one sweep per axis evaluates
// every plane strictly inside the cell, with the planar triangles on the cheaper side; the best
// plane splits the node when it costs less than the leaf, the depth limit and the reference
// bound allow it. Straddling triangles are clipped to each child's cell (Sutherland-Hodgman in
// double) and the clipped polygon's box, rounded outward and cut to the cell, becomes their new
// reference; a triangle whose clipped part is empty leaves that child.
#include "trace/accel/kd_tree.h"

#include <algorithm>
#include <cmath>

namespace candela::trace {
namespace {

struct Ref {
  uint32_t tri;
  Bounds3 box;
};

struct Split {
  int axis = -1;
  float pos = 0;
  bool planar_left = true;
  float cost = 0;
};

float half_surface(const Bounds3& b) {
  const Vec3 d = b.diagonal();
  return d.x * d.y + d.y * d.z + d.z * d.x;
}

float round_down(double x) {
  const float f = static_cast<float>(x);
  return double(f) > x ? std::nextafter(f, -kInfinity) : f;
}
float round_up(double x) {
  const float f = static_cast<float>(x);
  return double(f) < x ? std::nextafter(f, kInfinity) : f;
}

struct Point3d {
  double c[3];
};

// The box of triangle `tri` cut to `cell`; false when the cut is empty.
bool clip_to_cell(std::span<const Vec3> v, uint32_t tri, const Bounds3& cell, Bounds3& out) {
  Point3d poly[9], next[9];  // a triangle cut by six planes has at most nine corners
  int n = 3;
  for (int k = 0; k < 3; ++k) {
    const Vec3 p = v[3 * size_t(tri) + k];
    poly[k] = {{p.x, p.y, p.z}};
  }
  for (int plane = 0; plane < 6 && n > 0; ++plane) {
    const int a = plane / 2;
    const double bound = plane % 2 ? cell.hi[a] : cell.lo[a];
    const double sign = plane % 2 ? -1 : 1;  // inside: sign * (x - bound) >= 0
    int m = 0;
    for (int k = 0; k < n; ++k) {
      const Point3d& p = poly[k];
      const Point3d& q = poly[(k + 1) % n];
      const double dp = sign * (p.c[a] - bound), dq = sign * (q.c[a] - bound);
      if (dp >= 0) next[m++] = p;
      if ((dp >= 0) != (dq >= 0)) {
        const double s = dp / (dp - dq);
        Point3d x;
        for (int c = 0; c < 3; ++c) x.c[c] = p.c[c] + (q.c[c] - p.c[c]) * s;
        x.c[a] = bound;
        next[m++] = x;
      }
    }
    n = std::min(m, 9);
    std::copy(next, next + n, poly);
  }
  if (n == 0) return false;
  double lo[3] = {poly[0].c[0], poly[0].c[1], poly[0].c[2]}, hi[3] = {lo[0], lo[1], lo[2]};
  for (int k = 1; k < n; ++k)
    for (int a = 0; a < 3; ++a)
      lo[a] = std::min(lo[a], poly[k].c[a]), hi[a] = std::max(hi[a], poly[k].c[a]);
  for (int a = 0; a < 3; ++a) {
    out.lo[a] = std::max(round_down(lo[a]), cell.lo[a]);
    out.hi[a] = std::min(round_up(hi[a]), cell.hi[a]);
    if (out.lo[a] > out.hi[a]) return false;
  }
  return true;
}

class Builder {
 public:
  Builder(std::span<const Vec3> v, KdTree& tree) : v_(v), tree_(tree) {
    max_refs_ = kKdMaxReferences * (v.size() / 3);
  }

  void build(uint32_t node, const Bounds3& cell, std::vector<Ref>& refs, int depth) {
    KdBuildStats& st = tree_.stats;
    st.max_depth = std::max(st.max_depth, size_t(depth));
    const Split s = depth < tree_.depth_limit && refs.size() > 1 ? best_split(cell, refs) : Split{};
    if (s.axis < 0 || !(s.cost < kKdIntersectCost * float(refs.size())))
      return make_leaf(node, refs);
    Bounds3 lcell = cell, rcell = cell;
    lcell.hi[s.axis] = s.pos;
    rcell.lo[s.axis] = s.pos;
    std::vector<Ref> left, right;
    const int a = s.axis;
    for (const Ref& r : refs) {
      const bool planar = r.box.lo[a] == s.pos && r.box.hi[a] == s.pos;
      if (planar) {
        (s.planar_left ? left : right).push_back(r);
      } else if (r.box.hi[a] <= s.pos) {
        left.push_back(r);
      } else if (r.box.lo[a] >= s.pos) {
        right.push_back(r);
      } else {
        Ref c{r.tri, {}};
        if (clip_to_cell(v_, r.tri, lcell, c.box)) left.push_back(c);
        if (clip_to_cell(v_, r.tri, rcell, c.box)) right.push_back(c);
        st.clipped += 2;
      }
    }
    const size_t grown = left.size() + right.size();
    if (live_ + grown - refs.size() > max_refs_) {
      st.memory_bound = true;
      return make_leaf(node, refs);
    }
    live_ += grown - refs.size();
    std::vector<Ref>().swap(refs);
    const uint32_t first = static_cast<uint32_t>(tree_.nodes.size());
    tree_.nodes.resize(first + 2);
    tree_.nodes[node].bits = first << 2 | static_cast<uint32_t>(a);
    tree_.nodes[node].word = std::bit_cast<uint32_t>(s.pos);
    build(first, lcell, left, depth + 1);
    build(first + 1, rcell, right, depth + 1);
  }

  void start(size_t n) { live_ = n; }

 private:
  void make_leaf(uint32_t node, const std::vector<Ref>& refs) {
    KdNode& leaf = tree_.nodes[node];
    leaf.bits = static_cast<uint32_t>(refs.size()) << 2 | 3u;
    leaf.word = static_cast<uint32_t>(tree_.items.size());
    for (const Ref& r : refs) tree_.items.push_back(r.tri);
    ++tree_.stats.leaves;
    tree_.stats.empty_leaves += refs.empty();
  }

  // The cheapest plane over the three axes (axis -1 when none lies strictly inside the cell).
  Split best_split(const Bounds3& cell, const std::vector<Ref>& refs) {
    Split best;
    const float inv_area = 1.0f / half_surface(cell);
    const size_t n = refs.size();
    for (int a = 0; a < 3; ++a) {
      if (!(cell.lo[a] < cell.hi[a])) continue;
      starts_.clear(), ends_.clear(), planars_.clear();
      for (const Ref& r : refs) {
        if (r.box.lo[a] == r.box.hi[a]) {
          planars_.push_back(r.box.lo[a]);
        } else {
          starts_.push_back(r.box.lo[a]);
          ends_.push_back(r.box.hi[a]);
        }
      }
      std::sort(starts_.begin(), starts_.end());
      std::sort(ends_.begin(), ends_.end());
      std::sort(planars_.begin(), planars_.end());
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      const float cross_b = cell.hi[b] - cell.lo[b], cross_c = cell.hi[c] - cell.lo[c];
      const float cap = cross_b * cross_c, perimeter = cross_b + cross_c;
      size_t is = 0, ie = 0, ip = 0, nl = 0, nr = n;
      while (is < starts_.size() || ie < ends_.size() || ip < planars_.size()) {
        float p = kInfinity;
        if (is < starts_.size()) p = std::min(p, starts_[is]);
        if (ie < ends_.size()) p = std::min(p, ends_[ie]);
        if (ip < planars_.size()) p = std::min(p, planars_[ip]);
        size_t ps = 0, pe = 0, pp = 0;
        while (ie < ends_.size() && ends_[ie] == p) ++ie, ++pe;
        while (ip < planars_.size() && planars_[ip] == p) ++ip, ++pp;
        while (is < starts_.size() && starts_[is] == p) ++is, ++ps;
        nr -= pp + pe;
        if (p > cell.lo[a] && p < cell.hi[a]) {
          const float pl = (cap + (p - cell.lo[a]) * perimeter) * inv_area;
          const float pr = (cap + (cell.hi[a] - p) * perimeter) * inv_area;
          const float cl = cost(pl, pr, nl + pp, nr), cr = cost(pl, pr, nl, nr + pp);
          const float c_min = std::min(cl, cr);
          if (best.axis < 0 || c_min < best.cost) best = {a, p, cl <= cr, c_min};
        }
        nl += ps + pp;
      }
    }
    return best;
  }

  static float cost(float pl, float pr, size_t nl, size_t nr) {
    const float c = kKdTraversalCost + kKdIntersectCost * (pl * float(nl) + pr * float(nr));
    return nl == 0 || nr == 0 ? kKdEmptyBonus * c : c;
  }

  std::span<const Vec3> v_;
  KdTree& tree_;
  size_t max_refs_ = 0, live_ = 0;
  std::vector<float> starts_, ends_, planars_;
};

// The expected cost of a ray through the root, in triangle tests (a node costs K_T / K_I).
double tree_cost(const KdTree& t, uint32_t node, const Bounds3& cell, double inv_root) {
  const KdNode& n = t.nodes[node];
  const double rel = half_surface(cell) * inv_root;
  if (n.leaf()) return rel * n.payload();
  Bounds3 l = cell, r = cell;
  l.hi[n.axis()] = r.lo[n.axis()] = n.split();
  return rel * (kKdTraversalCost / kKdIntersectCost) + tree_cost(t, n.payload(), l, inv_root) +
         tree_cost(t, n.payload() + 1, r, inv_root);
}

}  // namespace

int kd_depth_limit(size_t n) {
  if (n < 2) return 8;
  return std::min(kMaxKdDepth, static_cast<int>(8 + 1.3 * std::log2(double(n))));
}

KdTree build_kd_tree(std::span<const Vec3> v) {
  KdTree tree;
  const size_t n = v.size() / 3;
  if (n == 0) return tree;
  for (const Vec3& p : v) tree.bounds.extend(p);
  for (int a = 0; a < 3; ++a)
    tree.magnitude =
        std::max({tree.magnitude, std::fabs(tree.bounds.lo[a]), std::fabs(tree.bounds.hi[a])});
  tree.depth_limit = kd_depth_limit(n);
  std::vector<Ref> refs(n);
  for (size_t t = 0; t < n; ++t) {
    refs[t].tri = static_cast<uint32_t>(t);
    for (int k = 0; k < 3; ++k) refs[t].box.extend(v[3 * t + k]);
  }
  tree.nodes.resize(1);
  Builder b(v, tree);
  b.start(n);
  b.build(0, tree.bounds, refs, 0);
  tree.stats.nodes = tree.nodes.size();
  tree.stats.references = tree.items.size();
  tree.stats.sah_cost =
      tree_cost(tree, 0, tree.bounds, 1.0 / std::max(double(half_surface(tree.bounds)), 1e-30));
  return tree;
}

}  // namespace candela::trace
