// Piecewise-constant 1D and 2D distributions (see distribution2d.h; pbrt-v3 Distribution1D and
// Distribution2D). The CDF is accumulated in double so that a million cells still end exactly at
// 1 after normalisation; lookups are binary searches over the CDF.
#include "light/distribution2d.h"

#include <algorithm>
#include <cmath>

namespace candela::light {

Distribution1D make_distribution1d(std::span<const float> f) {
  Distribution1D d;
  const size_t n = f.size();
  d.func.resize(n);
  for (size_t i = 0; i < n; ++i) d.func[i] = std::isfinite(f[i]) && f[i] > 0 ? f[i] : 0.0f;
  d.cdf.assign(n + 1, 0.0f);
  if (n == 0) return d;
  std::vector<double> sum(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) sum[i + 1] = sum[i] + d.func[i];
  const double total = sum[n];
  if (!(total > 0) || !std::isfinite(total)) {
    // Nothing to prefer: uniform cells, so every point keeps a density.
    std::fill(d.func.begin(), d.func.end(), 1.0f);
    for (size_t i = 0; i <= n; ++i) d.cdf[i] = static_cast<float>(double(i) / double(n));
    d.integral = 1;
    return d;
  }
  for (size_t i = 1; i <= n; ++i) d.cdf[i] = static_cast<float>(sum[i] / total);
  d.cdf[n] = 1;
  d.integral = static_cast<float>(total / double(n));
  return d;
}

namespace {

// The cell i with cdf[i] <= u < cdf[i + 1], skipping empty cells.
size_t find_cell(const Distribution1D& d, float u) {
  const auto it = std::upper_bound(d.cdf.begin(), d.cdf.end(), u);
  const size_t i = static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - d.cdf.begin()) - 1));
  return std::min(i, d.size() - 1);
}

}  // namespace

float sample_continuous(const Distribution1D& d, float u, float& pdf, size_t& cell) {
  cell = find_cell(d, u);
  const float lo = d.cdf[cell], span = d.cdf[cell + 1] - lo;
  const float du = span > 0 ? std::clamp((u - lo) / span, 0.0f, 1.0f) : 0.5f;
  pdf = d.integral > 0 ? d.func[cell] / d.integral : 0;
  // Keep the point inside [0, 1) even when du rounds to 1 in the last cell.
  return std::min((static_cast<float>(cell) + du) / static_cast<float>(d.size()), 0x1.fffffep-1f);
}

size_t sample_discrete(const Distribution1D& d, float u, float& pmf) {
  const size_t cell = find_cell(d, u);
  pmf = discrete_pmf(d, cell);
  return cell;
}

float discrete_pmf(const Distribution1D& d, size_t cell) {
  return cell < d.size() ? d.cdf[cell + 1] - d.cdf[cell] : 0.0f;
}

Distribution2D make_distribution2d(std::span<const float> f, size_t nu, size_t nv) {
  Distribution2D d;
  d.conditional.reserve(nv);
  std::vector<float> rows(nv);
  for (size_t v = 0; v < nv; ++v) {
    d.conditional.push_back(make_distribution1d(f.subspan(v * nu, nu)));
    // A row the uniform fallback filled has no weight of its own.
    double s = 0;
    for (size_t i = 0; i < nu; ++i) {
      const float x = f[v * nu + i];
      if (std::isfinite(x) && x > 0) s += x;
    }
    rows[v] = static_cast<float>(s / double(nu));
  }
  d.marginal = make_distribution1d(rows);
  return d;
}

Vec2 sample_continuous(const Distribution2D& d, Vec2 u, float& pdf) {
  float pdf_v = 0, pdf_u = 0;
  size_t row = 0, cell = 0;
  const float v = sample_continuous(d.marginal, u.y, pdf_v, row);
  const float uu = sample_continuous(d.conditional[row], u.x, pdf_u, cell);
  pdf = pdf_v * pdf_u;
  return {uu, v};
}

float pdf(const Distribution2D& d, Vec2 uv) {
  const size_t nv = d.marginal.size(), nu = d.conditional.empty() ? 0 : d.conditional[0].size();
  if (nu == 0 || nv == 0) return 0;
  const size_t iv = std::min(static_cast<size_t>(std::max(0.0f, uv.y) * float(nv)), nv - 1);
  const size_t iu = std::min(static_cast<size_t>(std::max(0.0f, uv.x) * float(nu)), nu - 1);
  const Distribution1D& row = d.conditional[iv];
  const float pv = d.marginal.integral > 0 ? d.marginal.func[iv] / d.marginal.integral : 0;
  const float pu = row.integral > 0 ? row.func[iu] / row.integral : 0;
  return pv * pu;
}

}  // namespace candela::light
