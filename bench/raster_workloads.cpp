// The rasterizer benchmark's scenes (raster_workloads.h).
#include "raster_workloads.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <tuple>

#include "io/obj.h"
#include "io/scene_file.h"

namespace candela::bench {
namespace {

scene::Material unlit_material() {
  scene::Material m;
  m.name = "unlit";
  m.color = {1, 1, 1};
  m.shading = scene::ShadingMode::Unlit;
  return m;
}

// An orthographic camera whose world units are pixels: x right, y up, looking down -z.
scene::Camera pixel_camera(int width, int height) {
  scene::Camera c;
  c.projection = scene::Projection::Orthographic;
  c.eye = {width / 2.0f, height / 2.0f, 1};
  c.target = {width / 2.0f, height / 2.0f, 0};
  c.ortho_height = static_cast<float>(height);
  c.near = 0.5f;
  c.far = 3.0f;
  return c;
}

Result<RasterWorkload> mesh_workload(const WorkloadOptions& o) {
  const std::string path = o.data_dir + "/meshes/stanford-bunny.obj";
  if (!std::filesystem::exists(path))
    return Error{path, 0, "not found (pass --data DIR, the shared test data)"};
  RasterWorkload w;
  scene::Scene& sc = w.scene;
  sc.image = {o.width, o.height, {0.05f, 0.05f, 0.08f}};
  sc.materials.push_back({});
  scene::Material m;
  m.name = "bunny";
  m.phong()->ka = 0.2f;
  m.phong()->kd = 1.0f;
  m.phong()->ks = 0;
  m.color = {0.9f, 0.85f, 0.8f};
  m.shading = scene::ShadingMode::Gouraud;
  sc.materials.push_back(m);
  auto node = io::add_obj(sc, path, 1);
  if (!node) return node.error();
  Bounds3 b;
  for (scene::Mesh& mesh : sc.meshes) {
    if (o.subdivide > 1) mesh = subdivide_mesh(mesh, o.subdivide);
    const Bounds3 mb = scene::mesh_bounds(mesh);
    b.extend(mb.lo), b.extend(mb.hi);
    w.triangles += mesh.triangle_count();
  }
  const Sphere s = bounding_sphere(b);
  // The model node: rotation * tilt * unit-sphere normalisation; the OBJ node is its child.
  sc.nodes.push_back({"model", {}, scene::kNone, scene::kNone, {*node}});
  const auto model = static_cast<scene::NodeId>(sc.nodes.size() - 1);
  sc.roots = {model};
  const Mat4 normalise = scale({1 / s.radius, 1 / s.radius, 1 / s.radius}) * translate(-s.center);
  sc.camera.eye = {0, 0, 3};
  sc.camera.target = {0, 0, 0};
  sc.camera.fov_y_deg = 40;
  sc.camera.near = 0.1f;
  sc.camera.far = 10;
  sc.ambient_light = {1, 1, 1};
  sc.lights.push_back(scene::DirectionalLight{normalize(Vec3{-0.4f, -0.6f, -1}), {1, 1, 1}, 1});
  w.animate = [model, normalise](scene::Scene& scene, int frame) {
    scene.nodes[model].local = rotate_axis_angle({0, 1, 0}, 2.0f * static_cast<float>(frame)) *
                               rotate_axis_angle({1, 0, 0}, 15) * normalise;
  };
  w.animate(sc, 0);
  w.work_per_frame = static_cast<double>(w.triangles);
  w.label = std::string("bunny ") + std::to_string(w.triangles) + " tris " +
            std::to_string(o.width) + "x" + std::to_string(o.height) + " Gouraud";
  return w;
}

RasterWorkload fill_workload(const WorkloadOptions& o, bool back_to_front) {
  constexpr int kLayers = 16;
  RasterWorkload w;
  scene::Scene& sc = w.scene;
  sc.image = {o.width, o.height, {0.05f, 0.05f, 0.08f}};
  sc.materials = {unlit_material()};
  sc.camera = pixel_camera(o.width, o.height);
  const auto W = static_cast<float>(o.width), H = static_cast<float>(o.height);
  for (int l = 0; l < kLayers; ++l) {
    scene::Mesh mesh;
    const float z = -0.1f * static_cast<float>(l);  // layer 0 nearest the camera
    mesh.positions = {{0, 0, z}, {W, 0, z}, {W, H, z}, {0, H, z}};
    const float t = static_cast<float>(l) / kLayers;
    mesh.colors = {{1, t, 0}, {0, 1, t}, {t, 0, 1}, {1, 1, t}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    sc.meshes.push_back(std::move(mesh));
  }
  for (int l = 0; l < kLayers; ++l) {
    const int layer = back_to_front ? kLayers - 1 - l : l;
    sc.nodes.push_back({"layer", {}, static_cast<scene::MeshId>(layer), 0, {}});
    sc.roots.push_back(static_cast<scene::NodeId>(sc.nodes.size() - 1));
  }
  w.triangles = 2 * kLayers;
  w.work_per_frame = double(kLayers) * o.width * o.height;
  w.rate_unit = "Mpixels/s";
  w.label = std::string("16 layers ") + (back_to_front ? "back to front" : "front to back") + " " +
            std::to_string(o.width) + "x" + std::to_string(o.height);
  return w;
}

RasterWorkload setup_workload(const WorkloadOptions& o) {
  constexpr size_t kTriangles = 1'000'000;
  RasterWorkload w;
  scene::Scene& sc = w.scene;
  sc.image = {o.width, o.height, {0.05f, 0.05f, 0.08f}};
  sc.materials = {unlit_material()};
  sc.camera = pixel_camera(o.width, o.height);
  scene::Mesh mesh;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> u01(0, 1);
  const auto W = static_cast<float>(o.width), H = static_cast<float>(o.height);
  for (size_t i = 0; i < kTriangles; ++i) {
    const Vec3 c{u01(rng) * (W - 8) + 4, u01(rng) * (H - 8) + 4, -u01(rng) * 2};
    const float area = 1 + 3 * u01(rng);
    // Two edge vectors at a random angle, scaled so that the triangle's area is `area`.
    const float a0 = u01(rng) * 2 * kPi, a1 = a0 + 0.5f + u01(rng) * 2.0f;
    const Vec3 e0{std::cos(a0), std::sin(a0), 0}, e1{std::cos(a1), std::sin(a1), 0};
    const float k = std::sqrt(2 * area / cross(e0, e1).z);
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    mesh.positions.push_back(c);
    mesh.positions.push_back(c + e0 * k);
    mesh.positions.push_back(c + e1 * k);
    for (int v = 0; v < 3; ++v) mesh.colors.push_back({u01(rng), u01(rng), u01(rng)});
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
  }
  sc.meshes.push_back(std::move(mesh));
  sc.nodes.push_back({"triangles", {}, 0, 0, {}});
  sc.roots = {0};
  w.triangles = kTriangles;
  w.work_per_frame = kTriangles;
  w.label = "1M triangles of 1-4 px^2 " + std::to_string(o.width) + "x" + std::to_string(o.height);
  return w;
}

Result<RasterWorkload> helmet_workload(const WorkloadOptions& o) {
  const std::string path = o.data_dir + "/gltf/DamagedHelmet/DamagedHelmet.glb";
  if (!std::filesystem::exists(path))
    return Error{path, 0, "not found (pass --data DIR, the shared test data)"};
  auto loaded = io::load_scene_file(path);
  if (!loaded) return loaded.error();
  RasterWorkload w;
  w.scene = std::move(loaded).value();
  for (const scene::Mesh& mesh : w.scene.meshes) w.triangles += mesh.triangle_count();
  w.work_per_frame = static_cast<double>(w.triangles);
  w.label = "DamagedHelmet " + std::to_string(w.triangles) + " tris " + std::to_string(o.width) +
            "x" + std::to_string(o.height) + " all maps";
  return w;
}

}  // namespace

Result<WorkloadKind> parse_workload(const std::string& name) {
  for (WorkloadKind k : {WorkloadKind::Mesh, WorkloadKind::FillBackToFront,
                         WorkloadKind::FillFrontToBack, WorkloadKind::Setup, WorkloadKind::Helmet})
    if (name == workload_name(k)) return k;
  return Error{"", 0, "unknown workload '" + name + "' (mesh, fill-btf, fill-ftb, setup, helmet)"};
}

const char* workload_name(WorkloadKind kind) {
  switch (kind) {
    case WorkloadKind::Mesh:
      return "mesh";
    case WorkloadKind::FillBackToFront:
      return "fill-btf";
    case WorkloadKind::FillFrontToBack:
      return "fill-ftb";
    case WorkloadKind::Setup:
      return "setup";
    case WorkloadKind::Helmet:
      return "helmet";
  }
  return "?";
}

Result<RasterWorkload> make_workload(WorkloadKind kind, const WorkloadOptions& o) {
  switch (kind) {
    case WorkloadKind::Mesh:
      return mesh_workload(o);
    case WorkloadKind::FillBackToFront:
      return fill_workload(o, true);
    case WorkloadKind::FillFrontToBack:
      return fill_workload(o, false);
    case WorkloadKind::Setup:
      return setup_workload(o);
    case WorkloadKind::Helmet:
      return helmet_workload(o);
  }
  return Error{"", 0, "unknown workload"};
}

scene::Mesh subdivide_mesh(const scene::Mesh& mesh, int n) {
  scene::Mesh out;
  out.name = mesh.name;
  const bool normals = mesh.normals.size() == mesh.positions.size();
  const bool colors = mesh.colors.size() == mesh.positions.size();
  const bool uvs = mesh.uvs.size() == mesh.positions.size();
  // A lattice point is (i, j, k) barycentric steps over the corners (a, b, c), i + j + k = n.
  // Points on an edge or a corner are keyed by the corners they mix (in index order) and the
  // weight of the second, so neighbouring triangles share them.
  std::map<std::tuple<uint32_t, uint32_t, int>, uint32_t> shared;
  const auto emit = [&](uint32_t a, uint32_t b, uint32_t c, int i, int j, int k) -> uint32_t {
    std::pair<uint32_t, int> on[3];  // the corners with non-zero weight
    int count = 0;
    for (const auto& cw : {std::pair{a, i}, std::pair{b, j}, std::pair{c, k}})
      if (cw.second != 0) on[count++] = cw;
    if (count < 3) {  // a corner or a point on an edge: shared with the neighbours
      if (count == 2 && on[1].first < on[0].first) std::swap(on[0], on[1]);
      const auto key = count == 1 ? std::tuple{on[0].first, on[0].first, 0}
                                  : std::tuple{on[0].first, on[1].first, on[1].second};
      const auto [it, fresh] = shared.try_emplace(key, static_cast<uint32_t>(out.positions.size()));
      if (!fresh) return it->second;
    }
    const float wa = float(i) / n, wb = float(j) / n, wc = float(k) / n;
    const auto mix = [&](const auto& v) { return v[a] * wa + v[b] * wb + v[c] * wc; };
    out.positions.push_back(mix(mesh.positions));
    if (normals) out.normals.push_back(normalize(mix(mesh.normals)));
    if (colors) out.colors.push_back(mix(mesh.colors));
    if (uvs) out.uvs.push_back(mix(mesh.uvs));
    return static_cast<uint32_t>(out.positions.size() - 1);
  };
  std::vector<uint32_t> row_lo, row_hi;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    // Row r holds the points with k = r (weight of c), j = 0..n-r; i = n - r - j.
    const auto row = [&](int r, std::vector<uint32_t>& v) {
      v.clear();
      for (int j = 0; j <= n - r; ++j) v.push_back(emit(a, b, c, n - r - j, j, r));
    };
    row(0, row_lo);
    for (int r = 0; r < n; ++r) {
      row(r + 1, row_hi);
      // Counter-clockwise like (a, b, c): up-triangles (lo j, lo j+1, hi j), down-triangles
      // (lo j+1, hi j+1, hi j).
      for (int j = 0; j < n - r; ++j) {
        out.indices.insert(out.indices.end(), {row_lo[j], row_lo[j + 1], row_hi[j]});
        if (j + 1 < n - r)
          out.indices.insert(out.indices.end(), {row_lo[j + 1], row_hi[j + 1], row_hi[j]});
      }
      std::swap(row_lo, row_hi);
    }
  }
  return out;
}

}  // namespace candela::bench
