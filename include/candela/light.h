// Light sources. Intensity times colour is linear; point and spot lights fall off as
// 1 / (constant + linear d + quadratic d^2) (attenuation = {constant, linear, quadratic}).
// Area lights are meshes with an emissive material (path and photon tracers, radiosity);
// Scene::set_environment adds light from every direction for those renderers.
#pragma once
#include <candela/types.h>

#include <variant>

namespace candela {

struct DirectionalLight {
  Float3 direction{0, -1, 0};  // the way the light travels, world space
  Float3 color{1, 1, 1};
  float intensity = 1;
};

struct PointLight {
  Float3 position{0, 0, 0};
  Float3 color{1, 1, 1};
  float intensity = 1;
  Float3 attenuation{1, 0, 0};
};

struct SpotLight {
  Float3 position{0, 0, 0};
  Float3 direction{0, -1, 0};
  Float3 color{1, 1, 1};
  float intensity = 1;
  Float3 attenuation{1, 0, 0};
  float inner_angle_deg = 20;  // full intensity inside, smooth falloff to the outer angle
  float outer_angle_deg = 30;
};

using Light = std::variant<DirectionalLight, PointLight, SpotLight>;

}  // namespace candela
