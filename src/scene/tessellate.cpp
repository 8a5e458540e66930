// The tessellator's sweep (see tessellate.h for the contract and the algorithm's choice).
// After the arrangement (tessellate_arrange.cpp), edges meet only at vertices. The vertices are
// visited in sweep order (y, then x). The active list holds the edges the sweep line crosses,
// left to right; each entry also describes the region to its right: its winding number (the
// region's left neighbour's minus the edge's winding, since a contour running down keeps its
// inside on its +x side in y-up axes) and, when the rule keeps it, the monotone polygon(s)
// being built there. At vertex v:
// - the edges ending at v (they are adjacent in the list) close the regions between them,
//   and v joins the right chain of the region to their left and the left chain of the region
//   to their right;
// - v with no edge ending at it splits the region it lies in: the region's polygon gets a
//   diagonal from its last vertex (the lowest one so far, de Berg's "helper") to v, and the
//   part of it on the far side of the diagonal becomes a new polygon starting at that vertex;
// - v with no edge starting at it merges the regions left and right of it: both polygons stay
//   open, pending, and the next vertex met in the merged region ends one of them (it lay on
//   its boundary) or both continue, split by the diagonal to v;
// - the edges starting at v enter the list in angular order, and regions between them start
//   new polygons with v at the top.
// Each monotone polygon is triangulated as its vertices arrive (a stack of its reflex chain).
#include "scene/tessellate.h"

#include <algorithm>

#include "scene/tessellate_arrange.h"

namespace candela::scene {
namespace {

using tess::ArrangedEdge;
using tess::sweep_before;

enum class Chain : uint8_t { Top, Left, Right };

// A y-monotone polygon being triangulated: the stack of its vertices not yet done with (de
// Berg 3.3: all but the first on one chain, a reflex one).
struct Monotone {
  std::vector<uint32_t> stack;
  Chain chain = Chain::Top;  // the chain of the stack's last vertex
};

struct Active {
  uint32_t edge;
  int winding;     // of the region to the right
  int poly = -1;   // its polygon, or the left one of a pending merge
  int right = -1;  // the right polygon of a pending merge, else -1
};

class Sweep {
 public:
  Sweep(const tess::Arrangement& arr, FillRule rule, Tessellation& out)
      : arr_(arr), p_(arr.points), rule_(rule), out_(out) {}

  Status run();

 private:
  bool inside(int winding) const { return winding_inside(winding, rule_); }
  Vec2d top(uint32_t e) const { return p_[arr_.edges[e].top]; }
  Vec2d bottom(uint32_t e) const { return p_[arr_.edges[e].bottom]; }

  void emit(uint32_t a, uint32_t b, uint32_t c) {
    const double o = orient2d(p_[a], p_[b], p_[c]);
    if (o > 0) out_.triangles.push_back({a, b, c});
    if (o < 0) out_.triangles.push_back({a, c, b});
    // o == 0: a collinear triple covers nothing.
  }
  int start(uint32_t v) {
    int id;
    if (!free_.empty()) {
      id = free_.back();
      free_.pop_back();
    } else {
      id = static_cast<int>(polys_.size());
      polys_.emplace_back();
    }
    polys_[id].stack.assign(1, v);
    polys_[id].chain = Chain::Top;
    return id;
  }
  void add(int id, uint32_t v, Chain chain);
  void close(int id, uint32_t v) {
    if (id < 0) return;
    auto& s = polys_[id].stack;
    for (size_t k = 0; k + 1 < s.size(); ++k) emit(v, s[k], s[k + 1]);
    s.clear();
    free_.push_back(id);
  }
  Status visit(uint32_t v);

  const tess::Arrangement& arr_;
  const std::vector<Vec2d>& p_;
  FillRule rule_;
  Tessellation& out_;
  std::vector<Active> active_;
  std::vector<Monotone> polys_;
  std::vector<int> free_;
  std::vector<std::vector<uint32_t>> ups_, downs_;  // per vertex: edges ending / starting there
};

void Sweep::add(int id, uint32_t v, Chain chain) {
  if (id < 0) return;
  Monotone& m = polys_[id];
  auto& s = m.stack;
  if (s.size() == 1 || chain != m.chain) {
    // v sees every stacked vertex: fan to them, keep the last one and v.
    for (size_t k = 0; k + 1 < s.size(); ++k) emit(v, s[k], s[k + 1]);
    const uint32_t last = s.back();
    s.assign({last, v});
  } else {
    uint32_t last = s.back();
    s.pop_back();
    // Cut ears while the diagonal from v to the vertex below the top lies inside: on the left
    // chain the inside is to the +x side (the middle vertex must be strictly left of the
    // diagonal), on the right chain to the -x side.
    while (!s.empty()) {
      const double o = orient2d(p_[s.back()], p_[v], p_[last]);
      if (chain == Chain::Left ? !(o > 0) : !(o < 0)) break;
      emit(v, last, s.back());
      last = s.back();
      s.pop_back();
    }
    s.push_back(last);
    s.push_back(v);
  }
  m.chain = chain;
}

Status Sweep::visit(uint32_t v) {
  const Vec2d pv = p_[v];
  auto& ups = ups_[v];
  auto& downs = downs_[v];
  // Position: the edges strictly left of v come first; those ending at v follow.
  const auto first_not_left = std::partition_point(
      active_.begin(), active_.end(),
      [&](const Active& a) { return orient2d(top(a.edge), bottom(a.edge), pv) < 0; });
  size_t pos = static_cast<size_t>(first_not_left - active_.begin());
  const size_t k = ups.size();
  if (k > 0) {
    bool found = pos + k <= active_.size();
    for (size_t i = 0; found && i < k; ++i) found = arr_.edges[active_[pos + i].edge].bottom == v;
    if (!found) {
      // Rounding put v a hair off the order: find the run of its edges by name.
      size_t i = 0;
      while (i < active_.size() && arr_.edges[active_[i].edge].bottom != v) ++i;
      pos = i;
      for (size_t j = 0; j < k; ++j)
        if (pos + j >= active_.size() || arr_.edges[active_[pos + j].edge].bottom != v)
          return Error{"", 0, "polygon arrangement inconsistent after rounding"};
    }
  } else if (downs.empty()) {
    return {};  // a point no edge reaches
  }
  const int w_left = pos > 0 ? active_[pos - 1].winding : 0;
  int left = -1, right = -1;  // the polygons continuing left and right of v
  if (k == 0) {
    if (inside(w_left)) {  // v splits the region it lies in
      Active& r = active_[pos - 1];
      if (r.poly < 0) return Error{"", 0, "polygon arrangement inconsistent after rounding"};
      if (r.right >= 0) {  // ... which is pending a merge: the diagonal is to the merge vertex
        add(r.poly, v, Chain::Right);
        add(r.right, v, Chain::Left);
        left = r.poly;
        right = r.right;
      } else if (polys_[r.poly].chain == Chain::Left) {
        left = start(polys_[r.poly].stack.back());
        add(left, v, Chain::Right);
        add(r.poly, v, Chain::Left);
        right = r.poly;
      } else {
        right = start(polys_[r.poly].stack.back());
        add(r.poly, v, Chain::Right);
        add(right, v, Chain::Left);
        left = r.poly;
      }
    }
  } else {
    if (inside(w_left)) {
      Active& r = active_[pos - 1];
      add(r.poly, v, Chain::Right);
      close(r.right, v);
      left = r.poly;
    }
    for (size_t i = pos; i + 1 < pos + k; ++i) {
      if (!inside(active_[i].winding)) continue;
      close(active_[i].poly, v);
      close(active_[i].right, v);
    }
    const Active& r = active_[pos + k - 1];
    if (inside(r.winding)) {
      if (r.right >= 0) {
        close(r.poly, v);
        add(r.right, v, Chain::Left);
        right = r.right;
      } else {
        add(r.poly, v, Chain::Left);
        right = r.poly;
      }
    }
    active_.erase(active_.begin() + static_cast<long>(pos),
                  active_.begin() + static_cast<long>(pos + k));
  }
  if (pos > 0) {
    active_[pos - 1].poly = left;
    active_[pos - 1].right = downs.empty() ? right : -1;  // no edge leaves v: a merge
  }
  if (downs.empty()) return {};
  // Left to right: e before f when f's far end is right of e's direction.
  std::sort(downs.begin(), downs.end(),
            [&](uint32_t e, uint32_t f) { return orient2d(pv, bottom(e), bottom(f)) < 0; });
  int w = w_left;
  std::vector<Active> entering;
  entering.reserve(downs.size());
  for (size_t i = 0; i < downs.size(); ++i) {
    w -= arr_.edges[downs[i]].winding;
    Active a{downs[i], w};
    if (i + 1 == downs.size())
      a.poly = right;
    else if (inside(w))
      a.poly = start(v);
    entering.push_back(a);
  }
  active_.insert(active_.begin() + static_cast<long>(pos), entering.begin(), entering.end());
  return {};
}

Status Sweep::run() {
  const size_t n = p_.size();
  ups_.assign(n, {});
  downs_.assign(n, {});
  for (uint32_t e = 0; e < arr_.edges.size(); ++e) {
    downs_[arr_.edges[e].top].push_back(e);
    ups_[arr_.edges[e].bottom].push_back(e);
  }
  std::vector<uint32_t> order(n);
  for (uint32_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](uint32_t a, uint32_t b) { return sweep_before(p_[a], p_[b]); });
  for (uint32_t v : order)
    if (auto ok = visit(v); !ok) return ok;
  return {};
}

}  // namespace

Result<Tessellation> tessellate(std::span<const std::vector<Vec2d>> contours, FillRule rule,
                                size_t max_points) {
  auto arranged = tess::arrange(contours, max_points);
  if (!arranged) return arranged.error();
  Tessellation out;
  out.contours_dropped = arranged->contours_dropped;
  out.crossings = arranged->crossings;
  Sweep sweep(*arranged, rule, out);
  if (auto ok = sweep.run(); !ok) return ok.error();
  out.vertices = std::move(arranged->points);
  out.source = std::move(arranged->source);
  return out;
}

}  // namespace candela::scene
