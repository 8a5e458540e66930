// Hemicube form factors drawn as item buffers by the rasterizer's stages (see hemicube.h).
#include "light/hemicube.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <string>

namespace candela::light {

namespace {

// A face's view coordinates as a signed permutation of the shooter frame (a, b, c) = (u, v, n)
// components: x = sx * frame[ix], y = frame[iy] (up), d = sd * frame[id] (distance ahead). The
// axes match raster::render's look-at cameras of the reference (hemicube_reference.cpp).
struct FaceAxes {
  int ix, iy, id;
  float sx, sd;
  bool top;
};
constexpr FaceAxes kFaces[kHemicubeFaces] = {
    {1, 0, 2, 1, 1, true},     // top: looks along n, up u, right v
    {1, 2, 0, -1, 1, false},   // +u: up n, right -v
    {1, 2, 0, 1, -1, false},   // -u: up n, right v
    {0, 2, 1, 1, 1, false},    // +v: up n, right u
    {0, 2, 1, -1, -1, false},  // -v: up n, right -u
};

// OpenGL's perspective depth for distance d ahead: z_clip = A d - B, w = d (z_ndc -1 at near,
// 1 at far). x_clip = x (90°: the face spans x/d in [-1, 1]); the top face's y_clip = y, a side
// face's y_clip = 2y - d: the off-centre frustum over y/d in [0, 1], its upper half only.
Vec4 to_clip(const Vec3& p, const FaceAxes& f, float A, float B) {
  const float x = f.sx * p[f.ix], y = p[f.iy], d = f.sd * p[f.id];
  return {x, f.top ? y : 2 * y - d, A * d - B, d};
}

// Bits 5f .. 5f + 4: which planes of face f's view volume point q (shooter frame) is outside:
// behind the eye (d <= 0), right (x > d), left (-x > d), top (y > d), bottom (top face -y > d,
// side faces y < 0). The same planes as the clip coordinates of to_clip; a triangle outside
// one of them covers no pixel centre of that face, which all lie half a pixel inside.
uint32_t frustum_outcodes(const Vec3& q) {
  uint32_t code = 0;
  for (int f = 0; f < kHemicubeFaces; ++f) {
    const FaceAxes& ax = kFaces[f];
    const float x = ax.sx * q[ax.ix], y = q[ax.iy], d = ax.sd * q[ax.id];
    const uint32_t bits = uint32_t(d <= 0) | uint32_t(x > d) << 1 | uint32_t(-x > d) << 2 |
                          uint32_t(y > d) << 3 | uint32_t(ax.top ? -y > d : y < 0) << 4;
    code |= bits << (5 * f);
  }
  return code;
}

}  // namespace

HemicubeDepth hemicube_depth(const PatchMesh& pm) {
  Bounds3 b;
  for (const Patch& p : pm.patches)
    for (const Vec3& v : p.p) b.extend(v);
  const float diag = b.empty() ? 1.0f : std::max(length(b.diagonal()), 1e-6f);
  return {1e-3f * diag, 2.0f * diag};
}

Result<Hemicube> make_hemicube(int res, int threads, const PatchMesh& pm) {
  if (res < 2 || res % 2 || res > 4096)
    return Error{"", 0,
                 "radiosity: the hemicube resolution must be even, in [2, 4096], got " +
                     std::to_string(res)};
  Hemicube h;
  h.res = res;
  h.depth = hemicube_depth(pm);
  h.executor = std::make_unique<parallel::Executor>(threads);
  // The welded vertices of all surfaces, one array; patch corners index into it (a patch's
  // corners are its surface's welded positions, bit for bit: radiosity_patches.cpp).
  std::vector<uint32_t> first(pm.surfaces.size());
  for (size_t s = 0; s < pm.surfaces.size(); ++s) {
    first[s] = uint32_t(h.vertices.size());
    h.vertices.insert(h.vertices.end(), pm.surfaces[s].positions.begin(),
                      pm.surfaces[s].positions.end());
  }
  h.corner_vertex.resize(3 * pm.patches.size());
  for (size_t k = 0; k < pm.patches.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      const Patch& p = pm.patches[k];
      h.corner_vertex[3 * k + c] = first[p.surface] + p.v[c];
      assert(h.vertices[h.corner_vertex[3 * k + c]] == p.p[c]);
    }
  h.top.assign(size_t(res) * res, 0);
  h.side.assign(size_t(res) * (res / 2), 0);
  const double da = 4.0 / (double(res) * res), pi = std::numbers::pi;
  double sum = 0;
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      const double u = (x + 0.5) * 2 / res - 1, v = (y + 0.5) * 2 / res - 1;
      const double r = u * u + v * v + 1;
      h.top[size_t(y) * res + x] = float(da / (pi * r * r));
      sum += da / (pi * r * r);
      if (v > 0) {
        h.side[size_t(y - res / 2) * res + x] = float(v * da / (pi * r * r));
        sum += 4 * v * da / (pi * r * r);
      }
    }
  for (float& f : h.top) f = float(f / sum);
  for (float& f : h.side) f = float(f / sum);
  return h;
}

double hemicube_form_factors(const PatchMesh& pm, uint32_t shooter, Hemicube& cube,
                             std::vector<float>& F) {
  const size_t n = pm.patches.size();
  F.assign(n, 0.0f);
  const Patch& sp = pm.patches[shooter];
  const Vec3 nrm = sp.normal;
  // A tangent frame (u, v, n); the faces' roll does not matter, the weights are symmetric.
  const Vec3 helper = std::fabs(nrm.x) < 0.6f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalize(cross(helper, nrm)), v = cross(nrm, u);
  const Vec3 eye = sp.centre + nrm * (0.5f * cube.depth.near);

  // Once per shot: the welded vertices into the shooter's frame with their frustum outcodes,
  // and every patch onto the list of each face whose view volume it may reach: a patch all of
  // whose corners lie outside one plane of a face (in frame coordinates) is skipped there
  // before any clip coordinate is made; one wholly below the shooter's plane reaches no face.
  // The shooter itself is left out.
  const size_t nv = cube.vertices.size();
  cube.frame.resize(nv);
  cube.outcodes.resize(nv);
  for (size_t i = 0; i < nv; ++i) {
    const Vec3 d = cube.vertices[i] - eye;
    cube.frame[i] = {dot(d, u), dot(d, v), dot(d, nrm)};
    cube.outcodes[i] = frustum_outcodes(cube.frame[i]);
  }
  for (std::vector<uint32_t>& list : cube.lists) list.clear();
  for (size_t k = 0; k < n; ++k) {
    const uint32_t* c = &cube.corner_vertex[3 * k];
    // Bit 5f + p: all three corners are outside plane p of face f.
    const uint32_t outside = cube.outcodes[c[0]] & cube.outcodes[c[1]] & cube.outcodes[c[2]];
    if (k == shooter) continue;
    for (int f = 0; f < kHemicubeFaces; ++f)
      if (((outside >> (5 * f)) & 0x1fu) == 0) cube.lists[f].push_back(uint32_t(k));
  }

  const float nr = cube.depth.near, fr = cube.depth.far;
  const float A = (fr + nr) / (fr - nr), B = 2 * fr * nr / (fr - nr);
  const int res = cube.res;
  cube.executor->parallel_for(kHemicubeFaces, 1, [&](size_t begin, size_t end) {
    for (size_t f = begin; f < end; ++f) {
      const FaceAxes& ax = kFaces[f];
      raster::ItemBuffer& buf = cube.faces[f];
      raster::clear_item_buffer(buf, res, ax.top ? res : res / 2);
      for (uint32_t k : cube.lists[f]) {
        const uint32_t* c = &cube.corner_vertex[3 * size_t(k)];
        const Vec3 &p0 = cube.frame[c[0]], &p1 = cube.frame[c[1]], &p2 = cube.frame[c[2]];
        raster::draw_item_triangle(buf, to_clip(p0, ax, A, B), to_clip(p1, ax, A, B),
                                   to_clip(p2, ax, A, B), k + 1);
      }
    }
  });

  // Summed in a fixed order: faces in kFaces order, pixels row by row.
  std::vector<uint32_t>& seen = cube.seen;
  seen.clear();
  for (int f = 0; f < kHemicubeFaces; ++f) {
    const raster::ItemBuffer& buf = cube.faces[f];
    const std::vector<float>& w = kFaces[f].top ? cube.top : cube.side;
    for (size_t px = 0; px < buf.id.size(); ++px) {
      const uint32_t id = buf.id[px];
      if (id == 0) continue;
      if (F[id - 1] == 0) seen.push_back(id - 1);
      F[id - 1] += w[px];
    }
    ++cube.renders;
    cube.fragments += buf.fragments;
  }
  double sum = 0;
  for (uint32_t j : seen) {
    const Patch& pj = pm.patches[j];
    if (dot(pj.normal, sp.centre - pj.centre) <= 0) {
      F[j] = 0;  // the back of a one-sided surface receives nothing
      continue;
    }
    sum += F[j];
  }
  return sum;
}

}  // namespace candela::light
