// Built-in shapes of a node's "shape": JSON in, a tessellated scene::Mesh appended (with its
// analytic surface for the ray tracer where there is one). Identical shapes share one Mesh: the
// parameters, printed to 9 digits, are the cache key. Tessellation is bounded by
// kMaxShapeSegments a parameter, and each new mesh is charged to the load's memory budget
// before it is built.
#include <sstream>

#include "io/scene_json.h"
#include "scene/shapes.h"

namespace candela::io::scene_json {

using scene::MaterialId;
using scene::MeshId;
using scene::NodeId;

namespace {

constexpr int kMaxSegments = kMaxShapeSegments;  // core/limits.h
// A shape's vertex: position, normal and uv.
constexpr uint64_t kShapeVertexBytes = 2 * sizeof(Vec3) + sizeof(Vec2);

// The memory of a tessellation of a x b cells (at most (a + 3)(b + 3) vertices with seams and
// caps, 2 (a + 2)(b + 2) triangles), charged before it is built: many large distinct shapes
// are refused by the budget instead of exhausting memory.
Status charge_shape(Context& c, const std::string& path, const std::string& type, int a, int b) {
  const uint64_t vertices = uint64_t(a + 3) * uint64_t(b + 3);
  const uint64_t triangles = 2 * uint64_t(a + 2) * uint64_t(b + 2);
  if (auto ok = c.budget->charge(
          vertices * kShapeVertexBytes + triangles * 3 * sizeof(uint32_t), c.source,
          path + ": " + type + " of " + std::to_string(triangles) + " triangles");
      !ok) {
    Error e = ok.error();
    e.file.clear();  // the top level adds the file; the message starts with the path
    return e;
  }
  return {};
}

}  // namespace

// Shape parameters are read into doubles-as-text for the cache key, so equal shapes share a mesh.
Result<MeshId> parse_shape(Context& c, const Json& j, const std::string& path) {
  CANDELA_TRY(const Json* o, object_at(j, path));
  const Json* t = member(*o, "type");
  if (!t)
    return fail(path, "missing \"type\" (cube, sphere, plane, disk, cylinder, cone, torus, path)");
  CANDELA_TRY(const std::string type, string_value(*t, join(path, "type")));
  const auto segs = [](int lo) {
    return [lo](const Json& v, const std::string& p) { return integer_in(v, p, lo, kMaxSegments); };
  };
  std::ostringstream key;
  key.precision(9);
  key << type;
  scene::Mesh mesh;
  if (type == "cube") {
    c.check_keys(*o, path, {"type", "size"});
    float size = 1;
    CANDELA_CHECK(read_key(*o, path, "size", size, positive));
    key << ':' << size;
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
    CANDELA_CHECK(charge_shape(c, path, type, 1, 1));
    mesh = scene::make_cube(size);
    mesh.analytic = {scene::AnalyticKind::Box, {size, size, size}};
  } else if (type == "sphere") {
    c.check_keys(*o, path, {"type", "radius", "segments", "rings"});
    float radius = 1;
    int segments = 32, rings = 16;
    CANDELA_CHECK(read_key(*o, path, "radius", radius, positive));
    CANDELA_CHECK(read_key(*o, path, "segments", segments, segs(3)));
    CANDELA_CHECK(read_key(*o, path, "rings", rings, segs(2)));
    key << ':' << radius << ':' << segments << ':' << rings;
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
    CANDELA_CHECK(charge_shape(c, path, type, segments, rings));
    mesh = scene::make_uv_sphere(radius, segments, rings);
    mesh.analytic = {scene::AnalyticKind::Sphere, {radius, radius, radius}};
  } else if (type == "plane") {
    c.check_keys(*o, path, {"type", "size_x", "size_z", "divisions"});
    float sx = 1, sz = 1;
    int divisions = 1;
    CANDELA_CHECK(read_key(*o, path, "size_x", sx, positive));
    CANDELA_CHECK(read_key(*o, path, "size_z", sz, positive));
    CANDELA_CHECK(read_key(*o, path, "divisions", divisions, segs(1)));
    key << ':' << sx << ':' << sz << ':' << divisions;
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
    CANDELA_CHECK(charge_shape(c, path, type, divisions, divisions));
    mesh = scene::make_plane(sx, sz, divisions);
    mesh.analytic = {scene::AnalyticKind::Plane, {sx, 0, sz}};
  } else if (type == "disk") {
    c.check_keys(*o, path, {"type", "radius", "segments"});
    float radius = 0.5f;
    int segments = 64;
    CANDELA_CHECK(read_key(*o, path, "radius", radius, positive));
    CANDELA_CHECK(read_key(*o, path, "segments", segments, segs(3)));
    key << ':' << radius << ':' << segments;
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
    CANDELA_CHECK(charge_shape(c, path, type, segments, 1));
    mesh = scene::make_disk(radius, segments);
    mesh.analytic = {scene::AnalyticKind::Disk, {radius, 0, radius}};
  } else if (type == "cylinder" || type == "cone") {
    c.check_keys(*o, path, {"type", "radius", "height", "segments"});
    float radius = 0.5f, height = 1;
    int segments = 32;
    CANDELA_CHECK(read_key(*o, path, "radius", radius, positive));
    CANDELA_CHECK(read_key(*o, path, "height", height, positive));
    CANDELA_CHECK(read_key(*o, path, "segments", segments, segs(3)));
    key << ':' << radius << ':' << height << ':' << segments;
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
    CANDELA_CHECK(charge_shape(c, path, type, segments, 2));
    mesh = type == "cone" ? scene::make_cone(radius, height, segments)
                          : scene::make_cylinder(radius, height, segments);
  } else if (type == "torus") {
    c.check_keys(*o, path,
                 {"type", "major_radius", "minor_radius", "major_segments", "minor_segments"});
    float major = 1, minor = 0.25f;
    int major_segments = 48, minor_segments = 24;
    CANDELA_CHECK(read_key(*o, path, "major_radius", major, positive));
    CANDELA_CHECK(read_key(*o, path, "minor_radius", minor, positive));
    CANDELA_CHECK(read_key(*o, path, "major_segments", major_segments, segs(3)));
    CANDELA_CHECK(read_key(*o, path, "minor_segments", minor_segments, segs(3)));
    key << ':' << major << ':' << minor << ':' << major_segments << ':' << minor_segments;
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
    CANDELA_CHECK(charge_shape(c, path, type, major_segments, minor_segments));
    mesh = scene::make_torus(major, minor, major_segments, minor_segments);
  } else if (type == "path") {
    std::string path_key;
    CANDELA_TRY(mesh, parse_path_shape(c, *o, path, path_key));
    key.str(path_key);
    if (auto hit = c.shape_cache.find(key.str()); hit != c.shape_cache.end()) return hit->second;
  } else {
    return fail(
        join(path, "type"),
        "unknown shape \"" + type + "\" (cube, sphere, plane, disk, cylinder, cone, torus, path)");
  }
  const MeshId id = static_cast<MeshId>(c.scene.meshes.size());
  c.scene.meshes.push_back(std::move(mesh));
  c.shape_cache.emplace(key.str(), id);
  return id;
}

}  // namespace candela::io::scene_json
