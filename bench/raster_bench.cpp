// `candela bench`: whole-frame rasterizer benchmarks, medians after a warm-up, at each thread
// count. The scenes follow the definitions so the figures compare with llvmpipe's:
//   mesh:  the Stanford bunny at 1920x1080, unit bounding sphere, camera at distance 3, 40 deg
//          fov, tilted 15 deg about x, turning 2 deg per frame about y, one directional light,
//          ambient 0.2 + diffuse, Gouraud, depth "less", back faces culled: ms and Mtris/s.
//   fill:  16 full-screen layers of two vertex-coloured triangles, depth test on, drawn back to
//          front (every fragment written) and front to back (all but one layer rejected).
//   setup: 1,000,000 random counter-clockwise triangles of 1 to 4 pixels^2, random depth and
//          colours, orthographic: Mtris/s.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "bench.h"
#include "core/timer.h"
#include "gi_bench.h"
#include "io/obj.h"
#include "raster/frame_memory.h"
#include "raster/pipeline.h"

namespace candela::bench {
namespace {

constexpr int kWidth = 1920, kHeight = 1080;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median ms per frame; `prepare(frame)` runs untimed before each frame.
template <class Prepare>
double time_frames(scene::Scene& sc, const raster::RasterSettings& rs, raster::Framebuffer& fb,
                   const BenchOptions& o, Prepare&& prepare) {
  std::vector<double> ms;
  raster::FrameMemory memory;
  for (int f = 0; f < o.warmup + o.frames; ++f) {
    prepare(f);
    Stopwatch sw;
    const auto stats = raster::render(sc, rs, fb, &memory);
    const double t = sw.milliseconds();
    if (!stats) {
      std::fprintf(stderr, "bench: %s\n", stats.error().to_string().c_str());
      return NAN;
    }
    if (f >= o.warmup) ms.push_back(t);
  }
  return median(ms);
}

scene::Material unlit_material() {
  scene::Material m;
  m.name = "unlit";
  m.color = {1, 1, 1};
  m.shading = scene::ShadingMode::Unlit;
  return m;
}

// An orthographic camera whose world units are pixels: x right, y up, looking down -z.
scene::Camera pixel_camera() {
  scene::Camera c;
  c.projection = scene::Projection::Orthographic;
  c.eye = {kWidth / 2.0f, kHeight / 2.0f, 1};
  c.target = {kWidth / 2.0f, kHeight / 2.0f, 0};
  c.ortho_height = kHeight;
  c.near = 0.5f;
  c.far = 3.0f;
  return c;
}

int bench_mesh(const BenchOptions& o) {
  const std::string path = o.data_dir + "/meshes/stanford-bunny.obj";
  if (!std::filesystem::exists(path)) {
    std::printf("mesh:  skipped, %s not found (pass --data DIR)\n", path.c_str());
    return 0;
  }
  scene::Scene sc;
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
  if (!node) {
    std::fprintf(stderr, "bench: %s\n", node.error().to_string().c_str());
    return 1;
  }
  Bounds3 b;
  for (const scene::Mesh& mesh : sc.meshes) {
    const Bounds3 mb = scene::mesh_bounds(mesh);
    b.extend(mb.lo), b.extend(mb.hi);
  }
  const Sphere s = bounding_sphere(b);
  size_t tris = 0;
  for (const scene::Mesh& mesh : sc.meshes) tris += mesh.triangle_count();
  // The model node: rotation * tilt * unit-sphere normalisation; the OBJ node is its child.
  sc.nodes.push_back({"model", {}, scene::kNone, scene::kNone, {*node}});
  const scene::NodeId model = static_cast<scene::NodeId>(sc.nodes.size() - 1);
  sc.roots = {model};
  const Mat4 normalise = scale({1 / s.radius, 1 / s.radius, 1 / s.radius}) * translate(-s.center);
  sc.camera.eye = {0, 0, 3};
  sc.camera.target = {0, 0, 0};
  sc.camera.fov_y_deg = 40;
  sc.camera.near = 0.1f;
  sc.camera.far = 10;
  sc.ambient_light = {1, 1, 1};
  sc.lights.push_back(scene::DirectionalLight{normalize(Vec3{-0.4f, -0.6f, -1}), {1, 1, 1}, 1});
  auto fb = raster::make_framebuffer(kWidth, kHeight);
  for (int threads : o.threads) {
    raster::RasterSettings rs;
    rs.threads = threads;
    const double ms = time_frames(sc, rs, *fb, o, [&](int frame) {
      sc.nodes[model].local =
          rotate_axis_angle({0, 1, 0}, 2.0f * frame) * rotate_axis_angle({1, 0, 0}, 15) * normalise;
    });
    std::printf(
        "mesh:  bunny %zu tris 1920x1080 Gouraud, %d thread%s: %7.2f ms/frame  %6.2f Mtris/s\n",
        tris, threads, threads == 1 ? " " : "s", ms, tris / (ms * 1e3));
  }
  return 0;
}

int bench_fill(const BenchOptions& o) {
  constexpr int kLayers = 16;
  scene::Scene sc;
  sc.materials = {unlit_material()};
  sc.camera = pixel_camera();
  for (int l = 0; l < kLayers; ++l) {
    scene::Mesh mesh;
    const float z = -0.1f * static_cast<float>(l);  // layer 0 nearest the camera
    mesh.positions = {{0, 0, z}, {kWidth, 0, z}, {kWidth, kHeight, z}, {0, kHeight, z}};
    const float t = static_cast<float>(l) / kLayers;
    mesh.colors = {{1, t, 0}, {0, 1, t}, {t, 0, 1}, {1, 1, t}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    sc.meshes.push_back(std::move(mesh));
  }
  auto fb = raster::make_framebuffer(kWidth, kHeight);
  const double pixels = double(kLayers) * kWidth * kHeight;
  for (int pass = 0; pass < 2; ++pass) {
    const bool back_to_front = pass == 0;
    sc.nodes.clear();
    sc.roots.clear();
    for (int l = 0; l < kLayers; ++l) {
      const int layer = back_to_front ? kLayers - 1 - l : l;
      sc.nodes.push_back({"layer", {}, static_cast<scene::MeshId>(layer), 0, {}});
      sc.roots.push_back(static_cast<scene::NodeId>(sc.nodes.size() - 1));
    }
    for (int threads : o.threads) {
      raster::RasterSettings rs;
      rs.threads = threads;
      const double ms = time_frames(sc, rs, *fb, o, [](int) {});
      std::printf("fill:  16 layers %s, %d thread%s: %7.2f ms/frame  %7.1f Mpixels/s\n",
                  back_to_front ? "back to front" : "front to back", threads,
                  threads == 1 ? " " : "s", ms, pixels / (ms * 1e3));
    }
  }
  return 0;
}

int bench_setup(const BenchOptions& o) {
  constexpr size_t kTriangles = 1'000'000;
  scene::Scene sc;
  sc.materials = {unlit_material()};
  sc.camera = pixel_camera();
  scene::Mesh mesh;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> u01(0, 1);
  for (size_t i = 0; i < kTriangles; ++i) {
    const Vec3 c{u01(rng) * (kWidth - 8) + 4, u01(rng) * (kHeight - 8) + 4, -u01(rng) * 2};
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
  auto fb = raster::make_framebuffer(kWidth, kHeight);
  for (int threads : o.threads) {
    raster::RasterSettings rs;
    rs.threads = threads;
    const double ms = time_frames(sc, rs, *fb, o, [](int) {});
    std::printf("setup: 1M triangles of 1-4 px^2, %d thread%s: %7.2f ms/frame  %6.2f Mtris/s\n",
                threads, threads == 1 ? " " : "s", ms, kTriangles / (ms * 1e3));
  }
  return 0;
}

}  // namespace

int run_bench(const BenchOptions& o) {
  const auto wanted = [&](const char* name) {
    return o.only.empty() || std::find(o.only.begin(), o.only.end(), name) != o.only.end();
  };
  std::printf("candela bench: %d warm-up + %d measured frames, median reported\n", o.warmup,
              o.frames);
  int rc = 0;
  if (wanted("mesh")) rc |= bench_mesh(o);
  if (wanted("fill")) rc |= bench_fill(o);
  if (wanted("setup")) rc |= bench_setup(o);
  if (wanted("trace"))
    rc |= run_trace_bench(
        {o.threads, o.frames, o.warmup, o.data_dir, o.examples_dir + "/whitted.json"});
  if (wanted("radiosity")) rc |= run_radiosity_bench(o.examples_dir, o.threads);
  const auto named = [&](const char* name) {
    return std::find(o.only.begin(), o.only.end(), name) != o.only.end();
  };
  if (named("gi") || named("gi-path") || named("gi-rms") ||
      named("gi-photon")) {  // opt-in: minutes
    GiBenchOptions g{o.threads, o.frames, o.warmup, o.examples_dir, o.gi_reference_spp};
    g.path = named("gi") || named("gi-path");
    g.rms = named("gi") || named("gi-rms");
    g.photon = named("gi") || named("gi-photon");
    rc |= run_gi_bench(g);
  }
  if (named("api-views") || named("api-memory"))
    rc |= run_api_bench(o, named("api-views"), named("api-memory"));
  if (named("trace-verify"))  // opt-in: slow
    rc |= run_trace_verify(o.data_dir, o.threads.empty() ? 0 : o.threads.back());
  if (named("trace-scaling"))  // opt-in: minutes
    rc |= run_trace_scaling({o.threads, o.frames, o.warmup, o.data_dir, ""});
  return rc;
}

}  // namespace candela::bench
