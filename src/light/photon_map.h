// Photon mapping (Jensen 1996, "Global illumination using photon maps"; Jensen 2001, "Realistic
// Image Synthesis Using Photon Mapping"). Pass 1, in the lights and scene, out two photon maps:
// photons are emitted from the lights in proportion to power (the environment too, from a disk
// of the scene's radius facing each sampled direction), scattered by the BSDFs with
// Russian roulette (survival = the max component of the sample's weight), and stored at every
// non-delta hit in the global map; a second emission stores only photons that reached a
// non-delta surface after one or more delta (mirror/glass) bounces, in the caustic map.
// Pass 2, in a camera ray, out radiance: the ray follows delta bounces to the first non-delta
// surface, where L = emission + direct light (one light sample, shadow ray) + caustic-map
// estimate + indirect diffuse by final gathering (BSDF-sampled rays whose first non-delta hit
// returns the global map's estimate). Estimates use the k nearest photons with Jensen's cone
// filter (k = 1): w = 1 - d / r, normalised by (1 - 2/3) pi r^2.
#pragma once
#include <cstdint>
#include <vector>

#include "light/path.h"
#include "light/photon_kdtree.h"
#include "parallel/parallel_for.h"

namespace candela::light {

struct PhotonSettings;

struct PhotonMaps {
  PhotonKdTree global, caustic;
  float radius = 0;  // the search radius used
};

PhotonMaps build_photon_maps(const GiScene& g, const PhotonSettings& settings,
                             const PathSettings& path, uint64_t seed, parallel::Executor& executor);

// The cone-filtered radiance estimate at p (normal n, BSDF b, toward wo) from `map`.
struct Bsdf;
Color photon_estimate(const PhotonKdTree& map, const PhotonSettings& settings, float radius,
                      const Bsdf& b, Vec3 p, Vec3 wo);

// The radiance along a camera ray: emission, direct light (one light sample, as the path
// tracer's), the caustic map, and the global map seen through `gather_rays` final-gather rays;
// delta lobes continue the camera path. Every vertex draws its light pick, light point, gather
// directions and continuation from the sampler's stratified pairs, as path_radiance does.
Color photon_radiance(const GiScene& g, const PhotonMaps& maps, const PhotonSettings& settings,
                      const PathSettings& path, trace::Ray ray, trace::RayCone cone,
                      PathSampler& sampler, PathCounts& counts);

}  // namespace candela::light
