// Scenes and measurements shared by the global-illumination tests: a scene file parsed from a
// string, meshes and quads added as their own nodes, the closed unit box (faces facing inwards),
// and the mean luminance of a render with its standard error.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "color/color_space.h"
#include "io/scene_file.h"
#include "light/render_gi.h"

namespace candela::test {

// The tests name the maps they write to the temp folder by absolute path, which a scene file may
// do only with allow_outside_paths (io/file_access.h).
inline scene::Scene parse_scene(const std::string& json) {
  io::LoadOptions options;
  options.allow_outside_paths = true;
  auto s = io::parse_scene_json(json, "test.json", ".", options);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().to_string());
  return s.ok() ? std::move(s).value() : scene::Scene{};
}

// Adds the mesh as its own root node.
inline void add_mesh(scene::Scene& s, scene::Mesh m, scene::MaterialId mat = 0) {
  s.meshes.push_back(std::move(m));
  scene::Node n;
  n.mesh = scene::MeshId(s.meshes.size() - 1);
  n.material = mat;
  s.nodes.push_back(n);
  s.roots.push_back(scene::NodeId(s.nodes.size() - 1));
}

// Adds the quad a b c d (counter-clockwise seen from its front) as its own node.
inline void add_quad(scene::Scene& s, Vec3 a, Vec3 b, Vec3 c, Vec3 d, scene::MaterialId mat) {
  scene::Mesh m;
  m.positions = {a, b, c, d};
  m.indices = {0, 1, 2, 0, 2, 3};
  add_mesh(s, std::move(m), mat);
}

// The quad with corners a, b, c, d facing `towards` (reordered when it faces away).
inline void add_quad_facing(scene::Scene& s, Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 towards) {
  const Vec3 n = cross(b - a, c - a), centre = (a + b + c + d) / 4.0f;
  if (dot(n, towards - centre) > 0)
    add_quad(s, a, b, c, d, 0);
  else
    add_quad(s, d, c, b, a, 0);
}

// The unit box's six faces, facing inwards, in the default material.
inline scene::Scene closed_box() {
  scene::Scene s;
  s.materials.push_back({});
  const Vec3 mid{0.5f, 0.5f, 0.5f};
  for (int axis = 0; axis < 3; ++axis)
    for (float w : {0.0f, 1.0f}) {
      Vec3 q[4];
      const float uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int k = 0; k < 4; ++k) {
        q[k][axis] = w;
        q[k][(axis + 1) % 3] = uv[k][0];
        q[k][(axis + 2) % 3] = uv[k][1];
      }
      add_quad_facing(s, q[0], q[1], q[2], q[3], mid);
    }
  return s;
}

struct GiMean {
  double value = 0;           // luminance of the image mean
  double stderr_ = 0;         // its standard error
  double pixel_variance = 0;  // of one sample's luminance, averaged over pixels
};
inline GiMean render_mean(const scene::Scene& s, const light::GiSettings& g, int w, int h,
                          trace::TraceImage* out = nullptr) {
  trace::TraceImage img;
  light::GiAccumulator acc;
  auto r = light::render_gi(s, g, w, h, img, &acc);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().to_string());
  if (!r.ok()) return {};
  EXPECT_EQ(r->rays.nonfinite, 0u);
  GiMean m;
  for (const Color& c : img.pixels) m.value += color::luminance(c);
  m.value /= double(img.pixels.size());
  m.pixel_variance = acc.mean_variance() * acc.samples;
  m.stderr_ = std::sqrt(acc.mean_variance() / double(img.pixels.size()));
  if (out) *out = std::move(img);
  return m;
}

}  // namespace candela::test
