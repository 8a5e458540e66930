// Text reader and writer of radiosity solutions (see radiosity_file.h).
#include "io/radiosity_file.h"

#include <fstream>
#include <limits>

namespace candela::io {

Status save_radiosity(const std::string& path, const std::vector<scene::Mesh>& surfaces) {
  std::ofstream f(path);
  if (!f) return Error{path, 0, "cannot open for writing"};
  f.precision(std::numeric_limits<float>::max_digits10);
  f << "candela-radiosity 1\nsurfaces " << surfaces.size() << "\n";
  for (const scene::Mesh& m : surfaces) {
    f << "surface " << m.positions.size() << " " << m.triangle_count() << "\n";
    for (size_t v = 0; v < m.positions.size(); ++v) {
      const Vec3 p = m.positions[v];
      const Vec3 n = v < m.normals.size() ? m.normals[v] : Vec3{};
      const Color c = v < m.colors.size() ? m.colors[v] : Color{};
      f << p.x << " " << p.y << " " << p.z << " " << n.x << " " << n.y << " " << n.z << " " << c.x
        << " " << c.y << " " << c.z << "\n";
    }
    for (size_t t = 0; t < m.triangle_count(); ++t)
      f << m.indices[3 * t] << " " << m.indices[3 * t + 1] << " " << m.indices[3 * t + 2] << "\n";
  }
  f.flush();
  if (!f) return Error{path, 0, "write failed"};
  return {};
}

Result<std::vector<scene::Mesh>> load_radiosity(const std::string& path) {
  std::ifstream f(path);
  if (!f) return Error{path, 0, "cannot open"};
  std::string magic, word;
  int version = 0;
  size_t surfaces = 0;
  if (!(f >> magic >> version) || magic != "candela-radiosity")
    return Error{path, 1, "not a candela radiosity file (expected \"candela-radiosity 1\")"};
  if (version != 1) return Error{path, 1, "unsupported version " + std::to_string(version)};
  if (!(f >> word >> surfaces) || word != "surfaces")
    return Error{path, 2, "expected \"surfaces S\""};
  constexpr size_t kMax = size_t{1} << 26;
  std::vector<scene::Mesh> sol;
  for (size_t s = 0; s < surfaces; ++s) {
    size_t nv = 0, nt = 0;
    if (!(f >> word >> nv >> nt) || word != "surface" || nv > kMax || nt > kMax)
      return Error{path, 0, "surface " + std::to_string(s) + ": expected \"surface V T\""};
    scene::Mesh m;
    m.name = "radiosity";
    m.positions.resize(nv), m.normals.resize(nv), m.colors.resize(nv);
    for (size_t v = 0; v < nv; ++v) {
      Vec3& p = m.positions[v];
      Vec3& n = m.normals[v];
      Color& c = m.colors[v];
      if (!(f >> p.x >> p.y >> p.z >> n.x >> n.y >> n.z >> c.x >> c.y >> c.z))
        return Error{path, 0,
                     "surface " + std::to_string(s) + ": truncated vertex " + std::to_string(v)};
    }
    m.indices.resize(3 * nt);
    for (uint32_t& i : m.indices) {
      if (!(f >> i))
        return Error{path, 0, "surface " + std::to_string(s) + ": truncated triangles"};
      if (i >= nv)
        return Error{path, 0, "surface " + std::to_string(s) + ": vertex index out of range"};
    }
    sol.push_back(std::move(m));
  }
  return sol;
}

}  // namespace candela::io
