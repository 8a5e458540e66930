// White-furnace tests per BSDF: the Monte Carlo albedo E[f cos / pdf] of every material is at
// most 1 (energy conservation), equals rho for Lambert, and the sampled weights agree with
// eval/pdf (estimated independently by uniform hemisphere sampling). 20k samples per case.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "light/bsdf.h"

using namespace candela;
using namespace candela::light;

namespace {

constexpr int kSamples = 20000;

Color albedo(const Bsdf& b, Vec3 wo) {
  SampleRng rng = SampleRng::make(1, 2, 3, 4);
  Color sum;
  for (int i = 0; i < kSamples; ++i) {
    const float u = rng.next(), u1 = rng.next(), u2 = rng.next();
    if (auto s = bsdf_sample(b, wo, u, u1, u2)) sum += s->weight;
  }
  return sum / float(kSamples);
}

// The same integral of the non-delta lobes by uniform hemisphere sampling and eval.
Color albedo_uniform(const Bsdf& b, Vec3 wo) {
  SampleRng rng = SampleRng::make(5, 6, 7, 8);
  Color sum;
  for (int i = 0; i < kSamples * 5; ++i) {
    const float z = rng.next(), phi = 2 * kPi * rng.next(),
                r = std::sqrt(std::max(0.0f, 1 - z * z));
    const Vec3 wi{r * std::cos(phi), r * std::sin(phi), z};
    sum += bsdf_eval(b, wo, wi) * (z * 2 * kPi);
  }
  return sum / float(kSamples * 5);
}

scene::Material material(scene::BsdfKind kind) {
  scene::Material m;
  m.color = {0.5f, 0.7f, 0.9f};
  m.phong()->bsdf = kind;
  m.phong()->ks = 0.3f;
  m.phong()->shininess = 20;
  return m;
}

const Vec3 kN{0, 0, 1};
const Vec3 kWos[] = {normalize(Vec3{0, 0, 1}), normalize(Vec3{0.5f, 0, 1}),
                     normalize(Vec3{1, 0.3f, 0.2f})};

}  // namespace

TEST(GiBsdf, LambertAlbedoIsRho) {
  const scene::Material m = material(scene::BsdfKind::Diffuse);
  for (Vec3 wo : kWos) {
    const Bsdf b = make_bsdf(*m.phong(), m.color, kN, kN, wo);
    const Color a = albedo(b, wo);
    EXPECT_NEAR(a.x, 0.5f, 0.005f);
    EXPECT_NEAR(a.y, 0.7f, 0.007f);
    EXPECT_NEAR(a.z, 0.9f, 0.009f);
    const Color u = albedo_uniform(b, wo);
    EXPECT_NEAR(u.z, 0.9f, 0.02f);
  }
}

TEST(GiBsdf, GlossyConservesEnergyAndMatchesEval) {
  for (float n : {1.0f, 20.0f, 200.0f}) {
    scene::Material m = material(scene::BsdfKind::Glossy);
    m.phong()->shininess = n;
    m.phong()->ks = 0.6f;  // color + ks > 1: the lobes are scaled down to sum to 1
    for (Vec3 wo : kWos) {
      const Bsdf b = make_bsdf(*m.phong(), m.color, kN, kN, wo);
      const Color a = albedo(b, wo);
      EXPECT_LE(a.x, 1.0f + 1e-3f);
      EXPECT_LE(a.z, 1.0f + 1e-3f);
      if (n <= 20) {  // a sharp lobe is too peaked for the uniform estimate
        const Color u = albedo_uniform(b, wo);
        EXPECT_NEAR(a.z, u.z, 0.03f) << "n " << n;
      }
    }
  }
}

TEST(GiBsdf, MirrorAndDielectricReturnTheirTint) {
  const scene::Material mirror = material(scene::BsdfKind::Mirror);
  scene::Material glass = material(scene::BsdfKind::Dielectric);
  glass.phong()->ior = 1.5f;
  for (Vec3 wo : kWos) {
    const Color a = albedo(make_bsdf(*mirror.phong(), mirror.color, kN, kN, wo), wo);
    EXPECT_NEAR(a.x, 1.0f, 1e-4f);  // specular colour white
    // From outside and from inside (total internal reflection at grazing angles).
    for (Vec3 w : {wo, -wo}) {
      const Bsdf b = make_bsdf(*glass.phong(), glass.color, kN, kN, w);
      const Color g = albedo(b, w);
      EXPECT_NEAR(g.x, 1.0f, 1e-4f);
    }
  }
}

TEST(GiBsdf, AutoMixtureStaysBelowOne) {
  scene::Material m;  // Phong defaults plus reflection and transparency
  m.color = {1, 1, 1};
  m.phong()->ks = 1;
  m.phong()->reflectivity = 0.3f;
  m.phong()->transparency = 0.3f;
  for (Vec3 wo : kWos) {
    const Color a = albedo(make_bsdf(*m.phong(), m.color, kN, kN, wo), wo);
    EXPECT_LE(a.x, 1.0f + 2e-3f);
    EXPECT_GT(a.x, 0.75f);  // the normalized Phong lobe loses what falls below the horizon
  }
}

// A glTF material through the path tracer's Bsdf: the sampled albedo equals the uniform
// estimate of eval (rough) and the glTF BRDF's own sampler's (shading/gltf_brdf.h), the lobe
// picks keep the path tracer's order (smooth lobes first), and at roughness 0 the delta lobe is
// the mirror of albedo F(n.wo) beside the diffuse lobe.
TEST(GiBsdf, GltfBrdfThroughTheBsdf) {
  const Color base{0.8f, 0.5f, 0.3f};
  for (Vec3 wo : kWos)
    for (float metallic : {0.0f, 0.5f, 1.0f}) {
      const Bsdf b = make_gltf_bsdf(base, metallic, 0.6f, kN, kN, wo);
      ASSERT_TRUE(b.gltf);
      EXPECT_FALSE(b.black());
      EXPECT_NEAR(b.p_diffuse + b.p_glossy, 1, 1e-6f);
      const Color a = albedo(b, wo), u = albedo_uniform(b, wo);
      const shading::GltfBrdf g = shading::gltf_brdf(base, metallic, 0.6f);
      SampleRng rng = SampleRng::make(1, 2, 3, 4);
      Color own;
      for (int i = 0; i < kSamples; ++i)
        if (auto s = shading::gltf_brdf_sample(g, kN, wo, rng.next(), rng.next(), rng.next()))
          own += s->weight / float(kSamples);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(a[c], u[c], 0.03f) << metallic;
        EXPECT_NEAR(a[c], own[c], 0.03f) << metallic;
        EXPECT_LE(a[c], 1.0f);
      }
    }
  const Vec3 wo = kWos[1];
  const Bsdf mirror = make_gltf_bsdf(base, 0, 0, kN, kN, wo);
  EXPECT_GT(mirror.p_mirror, 0);
  EXPECT_NEAR(mirror.p_diffuse + mirror.p_mirror, 1, 1e-6f);
  const Color f = shading::schlick_fresnel({0.04f, 0.04f, 0.04f}, wo.z);
  EXPECT_NEAR(mirror.mirror.x, f.x, 1e-6f);
  // Below p_diffuse the diffuse lobe (not delta), above it the mirror (weight F / p_mirror).
  const auto d = bsdf_sample(mirror, wo, 0.5f * mirror.p_diffuse, 0.3f, 0.6f);
  ASSERT_TRUE(d);
  EXPECT_FALSE(d->delta);
  const auto m = bsdf_sample(mirror, wo, mirror.p_diffuse + 0.5f * mirror.p_mirror, 0.3f, 0.6f);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->delta);
  EXPECT_NEAR(length(m->wi - Vec3{-wo.x, -wo.y, wo.z}), 0, 1e-6f);
  EXPECT_NEAR(m->weight.x * mirror.p_mirror, f.x, 1e-6f);
}
