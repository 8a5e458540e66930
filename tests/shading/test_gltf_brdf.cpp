// The glTF 2.0 BRDF (shading/gltf_brdf.h) against its defining properties:
// - white furnace: the directional albedo of a white surface, integrated by a midpoint rule
//   over the hemisphere (independent of the sampler), is <= 1 for a metal at every roughness and
//   angle, and for a dielectric head-on (the specification's mix exceeds 1 near grazing view);
//   the sampler's mean weight estimates the same integral; a white metal loses the energy
//   single-scattering GGX is known to lose (Kulla and Conty 2017): little when smooth, growing
//   with roughness, 1 - ln 2 left head-on at alpha = 1 (closed form);
// - reciprocity f(v, l) = f(l, v);
// - roughness 0 is a mirror: the sample is the reflection with weight Schlick F(n.v), and the
//   lobe at roughness 0.02 is its narrow limit;
// - chi-square goodness of fit of sampled directions (visible-normal sampling alone for a metal,
//   the diffuse mixture for a dielectric) against the stated pdf, on equal-solid-angle bins.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "shading/gltf_brdf.h"

namespace candela::shading {
namespace {

const Vec3 kN{0, 0, 1};

Vec3 direction(float cos_theta, float phi) {
  const float s = std::sqrt(std::max(0.0f, 1 - cos_theta * cos_theta));
  return {s * std::cos(phi), s * std::sin(phi), cos_theta};
}

// Albedo integral of f cos over the hemisphere by the midpoint rule in (cos theta, phi), which
// is equal-area (d omega = d cos d phi). Fine enough near the mirror peak for roughness >= 0.1.
Color albedo_quadrature(const GltfBrdf& b, Vec3 v, int nz = 1024, int nphi = 512) {
  Color sum;
  for (int i = 0; i < nz; ++i) {
    const float z = (float(i) + 0.5f) / float(nz);
    for (int j = 0; j < nphi; ++j) {
      const Vec3 l = direction(z, 2 * kPi * (float(j) + 0.5f) / float(nphi));
      sum += gltf_brdf_eval(b, kN, v, l) * z;
    }
  }
  return sum * (2 * kPi / (float(nz) * float(nphi)));
}

Color albedo_sampled(const GltfBrdf& b, Vec3 v, int n) {
  SampleRng rng{42};
  Color sum;
  for (int k = 0; k < n; ++k)
    if (auto s = gltf_brdf_sample(b, kN, v, rng.next(), rng.next(), rng.next())) sum += s->weight;
  return sum / float(n);
}

TEST(GltfBrdf, WhiteFurnaceEnergyAtMostOne) {
  for (float metallic : {0.0f, 1.0f})
    for (float roughness : {0.3f, 0.5f, 0.8f, 1.0f})
      for (float cos_v : {0.1f, 0.5f, 1.0f}) {
        const GltfBrdf b = gltf_brdf({1, 1, 1}, metallic, roughness);
        const Vec3 v = direction(cos_v, 0.3f);
        const float e = albedo_quadrature(b, v).x;
        // The specification's dielectric mix weights the diffuse lobe by 1 - F(v.h), not by
        // what the specular lobe leaves: near grazing view it returns more than it receives
        // (1.03 at cos 0.5 and 1.28 at cos 0.1, roughness 0.3). A metal never does.
        if (metallic == 1 || cos_v == 1) {
          EXPECT_LE(e, 1.0f) << "metallic " << metallic << " roughness " << roughness;
        } else {
          EXPECT_LE(e, 1.3f) << "roughness " << roughness;
        }
        EXPECT_GT(e, 0.3f);
        // The sampler's estimate of the same integral (its weights are f cos / pdf).
        EXPECT_NEAR(albedo_sampled(b, v, 200000).x, e, 0.01f)
            << "metallic " << metallic << " roughness " << roughness << " cos " << cos_v;
      }
  // Smoother lobes are too narrow for the quadrature: the sampler alone (white metal).
  for (float cos_v : {0.1f, 0.5f, 1.0f})
    EXPECT_LE(albedo_sampled(gltf_brdf({1, 1, 1}, 1, 0.1f), direction(cos_v, 0), 200000).x, 1.0f);
}

TEST(GltfBrdf, SingleScatteringLossGrowsWithRoughness) {
  const Vec3 v = direction(1.0f, 0);
  float previous = 1.0f;
  for (float roughness : {0.1f, 0.25f, 0.5f, 0.75f, 1.0f}) {
    const float e = albedo_sampled(gltf_brdf({1, 1, 1}, 1, roughness), v, 200000).x;
    EXPECT_LT(e, previous + 1e-3f) << roughness;
    previous = e;
    if (roughness == 0.1f) {
      EXPECT_GT(e, 0.99f);  // smooth: (almost) nothing lost
    }
  }
  // alpha = 1 head-on has a closed form: D = 1 / pi and V = 1 / (2 (n.l + 1)), so
  // E = integral over [0, 1] of z / (1 + z) dz = 1 - ln 2 = 0.307: 69% of the light is lost.
  const float exact = 1 - std::log(2.0f);
  EXPECT_NEAR(albedo_quadrature(gltf_brdf({1, 1, 1}, 1, 1), v).x, exact, 1e-4f);
  EXPECT_NEAR(previous, exact, 0.005f);
}

TEST(GltfBrdf, Reciprocal) {
  SampleRng rng{3};
  for (int k = 0; k < 1000; ++k) {
    const GltfBrdf b =
        gltf_brdf({rng.next(), rng.next(), rng.next()}, rng.next(), 0.05f + 0.95f * rng.next());
    const Vec3 v = direction(0.02f + 0.98f * rng.next(), 2 * kPi * rng.next());
    const Vec3 l = direction(0.02f + 0.98f * rng.next(), 2 * kPi * rng.next());
    const Color a = gltf_brdf_eval(b, kN, v, l), c = gltf_brdf_eval(b, kN, l, v);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], c[i], 1e-5f * std::max(1.0f, a[i]));
  }
}

TEST(GltfBrdf, RoughnessZeroIsAMirror) {
  const Color base{0.9f, 0.6f, 0.3f};
  const GltfBrdf b = gltf_brdf(base, 1, 0);
  ASSERT_TRUE(b.delta());
  const Vec3 v = direction(0.6f, 1.0f);
  const float ps = gltf_specular_probability(b, 0.6f);
  EXPECT_EQ(ps, 1.0f);  // a metal has no diffuse lobe
  const auto s = gltf_brdf_sample(b, kN, v, 0.5f, 0.3f, 0.7f);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->delta);
  const Vec3 mirror{-v.x, -v.y, v.z};
  EXPECT_NEAR(length(s->l - mirror), 0, 1e-6f);
  const Color f = schlick_fresnel(base, 0.6f);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s->weight[i] * ps, f[i], 1e-6f);
  // No non-delta part for a metal: nothing for light sampling to find.
  EXPECT_EQ(max_component(gltf_brdf_eval(b, kN, v, mirror)), 0);
  // Roughness 0.02: 99% of samples within 1 degree of the mirror (GGX's tail puts about 0.2%
  // beyond), the mean weight that F.
  const GltfBrdf narrow = gltf_brdf(base, 1, 0.02f);
  ASSERT_FALSE(narrow.delta());
  SampleRng rng{5};
  Color mean;
  int near_mirror = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const auto t = gltf_brdf_sample(narrow, kN, v, rng.next(), rng.next(), rng.next());
    ASSERT_TRUE(t);
    near_mirror += dot(t->l, mirror) > std::cos(kPi / 180);
    mean += t->weight / float(n);
  }
  EXPECT_GT(near_mirror, n * 99 / 100);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(mean[i], f[i], 0.01f * f[i]);
}

TEST(GltfBrdf, OutOfRangeParametersAndDirectionsBelow) {
  // Factors outside [0, 1] clamp (a file may state them): metallic 2 is metallic 1.
  const GltfBrdf a = gltf_brdf({0.5f, 0.5f, 0.5f}, 2, -1), b = gltf_brdf({0.5f, 0.5f, 0.5f}, 1, 0);
  EXPECT_EQ(a.f0.x, b.f0.x);
  EXPECT_EQ(a.alpha, b.alpha);
  const GltfBrdf g = gltf_brdf({0.5f, 0.5f, 0.5f}, 0, 0.5f);
  const Vec3 up = direction(0.5f, 0), down{0.2f, 0, -0.9f};
  EXPECT_EQ(max_component(gltf_brdf_eval(g, kN, up, normalize(down))), 0);
  EXPECT_EQ(max_component(gltf_brdf_eval(g, kN, normalize(down), up)), 0);
  EXPECT_EQ(gltf_brdf_pdf(g, kN, up, normalize(down)), 0);
  EXPECT_FALSE(gltf_brdf_sample(g, kN, normalize(down), 0.5f, 0.5f, 0.5f));
}

// Pearson's chi-square of n samples of l against the pdf, on nz x nphi equal-solid-angle bins
// of the hemisphere (expected counts by a 6x6 midpoint rule per bin) plus one bin for samples
// that fall below (the specular lobe's mass beyond the horizon). Bins expecting < 5 are pooled.
// Returns the Wilson-Hilferty normal deviate of the statistic (about N(0, 1) when they agree).
double chi_square_z(const GltfBrdf& b, Vec3 v, int n) {
  constexpr int nz = 16, nphi = 32, sub = 6;
  std::vector<double> observed(nz * nphi + 1), expected(nz * nphi + 1);
  SampleRng rng{11};
  for (int k = 0; k < n; ++k) {
    const auto s = gltf_brdf_sample(b, kN, v, rng.next(), rng.next(), rng.next());
    if (!s) {
      observed.back() += 1;
      continue;
    }
    float phi = std::atan2(s->l.y, s->l.x);
    if (phi < 0) phi += 2 * kPi;
    const int iz = std::min(nz - 1, int(s->l.z * nz));
    const int ip = std::min(nphi - 1, int(phi / (2 * kPi) * nphi));
    observed[size_t(iz * nphi + ip)] += 1;
  }
  double inside = 0;
  for (int iz = 0; iz < nz; ++iz)
    for (int ip = 0; ip < nphi; ++ip) {
      double e = 0;
      for (int a = 0; a < sub; ++a)
        for (int c = 0; c < sub; ++c) {
          const float z = (float(iz) + (float(a) + 0.5f) / sub) / nz;
          const float phi = 2 * kPi * (float(ip) + (float(c) + 0.5f) / sub) / nphi;
          e += gltf_brdf_pdf(b, kN, v, direction(z, phi));
        }
      e *= (1.0 / nz) * (2 * kPi / nphi) / (sub * sub);
      expected[size_t(iz * nphi + ip)] = e * n;
      inside += e;
    }
  expected.back() = std::max(0.0, 1 - inside) * n;
  double chi2 = 0, pooled_o = 0, pooled_e = 0;
  int dof = -1;
  for (size_t i = 0; i < expected.size(); ++i) {
    if (expected[i] < 5) {
      pooled_o += observed[i], pooled_e += expected[i];
      continue;
    }
    chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
    ++dof;
  }
  if (pooled_e >= 5) {
    chi2 += (pooled_o - pooled_e) * (pooled_o - pooled_e) / pooled_e;
    ++dof;
  } else {
    EXPECT_LT(pooled_o, 20) << "samples where the pdf says there are (almost) none";
  }
  EXPECT_GT(dof, 100);
  const double k = dof, t = 2 / (9 * k);
  return (std::cbrt(chi2 / k) - (1 - t)) / std::sqrt(t);
}

TEST(GltfBrdf, SampledDirectionsFollowThePdf) {
  for (float roughness : {0.3f, 0.6f, 1.0f})
    for (float cos_v : {0.3f, 0.9f}) {
      const Vec3 v = direction(cos_v, 0.4f);
      // A white metal: c_diff = 0, so every sample is a visible-normal sample (Heitz 2018).
      EXPECT_LT(chi_square_z(gltf_brdf({1, 1, 1}, 1, roughness), v, 400000), 3.7)
          << "metal, roughness " << roughness << " cos " << cos_v;
      EXPECT_LT(chi_square_z(gltf_brdf({0.7f, 0.5f, 0.3f}, 0, roughness), v, 400000), 3.7)
          << "dielectric, roughness " << roughness << " cos " << cos_v;
    }
}

// Direct lighting: a point light 2 above p with quadratic attenuation (1 / (1 + d^2) = 1 / 5)
// and a light behind the surface (no contribution), plus ambient x occlusion x base.
TEST(GltfShade, PunctualLightsByTheBrdfPlusAmbient) {
  scene::PointLight point;
  point.position = {0, 0, 2};
  point.color = {1, 0.5f, 0.25f};
  point.intensity = 4;
  point.attenuation = {1, 0, 1};
  const std::vector<scene::Light> lights{point, scene::DirectionalLight{{0, 0, 1}, {1, 1, 1}, 3}};
  const auto prepared = prepare_lights(lights, Mat4{});
  const Color base{0.6f, 0.4f, 0.2f};
  const GltfBrdf b = gltf_brdf(base, 0.3f, 0.5f);
  const Vec3 p{0, 0, 0}, v = direction(0.8f, 0.5f), l{0, 0, 1};
  const Color ambient{0.1f, 0.2f, 0.3f};
  const Color got = gltf_shade(b, base, 0.5f, p, kN, v, prepared, ambient);
  const Color want = ambient * base * 0.5f + gltf_brdf_eval(b, kN, v, l) * point.color * (4.0f / 5);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1e-6f);
}

}  // namespace
}  // namespace candela::shading
