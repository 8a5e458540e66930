// Piecewise-constant distributions for importance sampling (pbrt-v3 sections 13.3.1 and 14.2.4).
// In: a non-negative step function of n cells over [0, 1) (1D), or nu x nv cells over [0, 1)^2
// (2D, row-major with rows along v). Out: samples distributed like the function, with their
// density with respect to [0, 1) (continuous) or their probability (discrete). 2D samples draw the
// row v from the marginal (row integrals), then u from that row's conditional. A function that
// is zero everywhere (or has a non-finite sum) is sampled uniformly, so a density is always
// defined and is > 0 exactly where it says so.
#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "core/vec.h"

namespace candela::light {

struct Distribution1D {
  std::vector<float> func;  // the cells' values (negative or non-finite entries read as 0)
  std::vector<float> cdf;   // func.size() + 1 entries, cdf[0] = 0, cdf[n] = 1
  float integral = 0;       // of func over [0, 1): sum / n
  size_t size() const { return func.size(); }
};
Distribution1D make_distribution1d(std::span<const float> f);

// A point in [0, 1) with density pdf = func[cell] / integral; u in [0, 1).
float sample_continuous(const Distribution1D& d, float u, float& pdf, size_t& cell);
// A cell with probability pmf = func[cell] / (integral * n).
size_t sample_discrete(const Distribution1D& d, float u, float& pmf);
float discrete_pmf(const Distribution1D& d, size_t cell);

struct Distribution2D {
  std::vector<Distribution1D> conditional;  // one per row (v), over u
  Distribution1D marginal;                  // over v: the rows' integrals
};
// f has nu * nv entries, row v at f[v * nu, (v + 1) * nu).
Distribution2D make_distribution2d(std::span<const float> f, size_t nu, size_t nv);
// (u, v) in [0, 1)^2 with density pdf over the unit square.
Vec2 sample_continuous(const Distribution2D& d, Vec2 u, float& pdf);
float pdf(const Distribution2D& d, Vec2 uv);

}  // namespace candela::light
