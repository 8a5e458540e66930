// Text reader and writer of radiosity solutions (see radiosity_file.h). Before a surface's
// arrays are allocated, its declared counts are checked against the bytes left in the file (a
// vertex line takes at least 18 bytes, "0 0 0 0 0 0 0 0 0\n", a triangle line 6) and charged to
// the memory budget.
#include "io/radiosity_file.h"

#include <limits>
#include <sstream>

#include "io/atomic_write.h"
#include "io/file_access.h"

namespace candela::io {
namespace {

constexpr uint64_t kMinVertexLine = 18, kMinTriangleLine = 6;

Result<std::vector<scene::Mesh>> load(const std::string& path, const Limits& limits) {
  Budget budget(limits);
  auto text = read_file(path, "radiosity solution", budget);
  if (!text) return text.error();
  if (auto ok = budget.charge(text->size(), path, "the text of the solution"); !ok)
    return ok.error();
  std::istringstream f(std::move(*text));
  const uint64_t size = f.str().size();
  const auto left = [&] {
    const auto at = f.tellg();
    return at < 0 ? 0 : size - uint64_t(at);
  };
  std::string magic, word;
  int version = 0;
  size_t surfaces = 0;
  if (!(f >> magic >> version) || magic != "candela-radiosity")
    return Error{path, 1, "not a candela radiosity file (expected \"candela-radiosity 1\")"};
  if (version != 1) return Error{path, 1, "unsupported version " + std::to_string(version)};
  if (!(f >> word >> surfaces) || word != "surfaces")
    return Error{path, 2, "expected \"surfaces S\""};
  std::vector<scene::Mesh> sol;
  for (size_t s = 0; s < surfaces; ++s) {
    const std::string where = "surface " + std::to_string(s);
    uint64_t nv = 0, nt = 0;
    if (!(f >> word >> nv >> nt) || word != "surface")
      return Error{path, 0, where + ": expected \"surface V T\""};
    const uint64_t need =
        saturating_add(saturating_mul(nv, kMinVertexLine), saturating_mul(nt, kMinTriangleLine));
    if (need > left())
      return Error{path, 0,
                   where + " declares " + std::to_string(nv) + " vertices and " +
                       std::to_string(nt) + " triangles, more than the " + std::to_string(left()) +
                       " bytes left can hold (truncated?)"};
    if (auto ok = budget.charge(nv * 3 * sizeof(Vec3) + nt * 3 * sizeof(uint32_t), path,
                                where + " (" + std::to_string(nv) + " vertices)");
        !ok)
      return ok.error();
    scene::Mesh m;
    m.name = "radiosity";
    m.positions.resize(nv), m.normals.resize(nv), m.colors.resize(nv);
    for (size_t v = 0; v < nv; ++v) {
      Vec3& p = m.positions[v];
      Vec3& n = m.normals[v];
      Color& c = m.colors[v];
      if (!(f >> p.x >> p.y >> p.z >> n.x >> n.y >> n.z >> c.x >> c.y >> c.z))
        return Error{path, 0, where + ": truncated vertex " + std::to_string(v)};
    }
    m.indices.resize(3 * nt);
    for (uint32_t& i : m.indices) {
      if (!(f >> i)) return Error{path, 0, where + ": truncated triangles"};
      if (i >= nv) return Error{path, 0, where + ": vertex index out of range"};
    }
    sol.push_back(std::move(m));
  }
  return sol;
}

}  // namespace

Status save_radiosity(const std::string& path, const std::vector<scene::Mesh>& surfaces) {
  std::ostringstream f;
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
  return write_file_atomically(path, f.str(), "radiosity solution");
}

Result<std::vector<scene::Mesh>> load_radiosity(const std::string& path, const Limits& limits) {
  try {
    return load(path, limits);
  } catch (const std::exception& e) {  // allocation failure
    return Error{path, 0, std::string("cannot load radiosity solution: ") + e.what()};
  }
}

}  // namespace candela::io
