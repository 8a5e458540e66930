// candela-llvmpipe: the peer of the rasterizer benchmark. Renders one workload of
// raster_workloads.h through OpenGL on Mesa's llvmpipe (OSMesa, off-screen, RGBA8 colour and a
// 24-bit depth buffer) with the same camera matrices, light, material, mesh and image size as
// candela, and answers timing requests on stdin so that candela-bench can alternate frames
// between the two renderers (llvmpipe_peer.h). Threads: llvmpipe reads LP_NUM_THREADS.
//   candela-llvmpipe --workload mesh|fill-btf|fill-ftb|setup [--width W --height H]
//                    [--subdivide N] [--data DIR]
// Protocol, one line each way:
//   "frames F K" -> K frames of the workload's frames F, F+1, ...: "ms1 ms2 ... msK"
//   "check F"    -> frame F with GL_SAMPLES_PASSED and GL_PRIMITIVES_GENERATED queries:
//                   "samples_passed primitives_generated"
//   "quit"
// A frame is glClear + the draws + glFinish: what candela's render() does for its framebuffer.
// Each mesh lives in a static vertex buffer (positions, and normals or colours) uploaded once.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "../raster_workloads.h"
#include "scene/camera.h"

namespace candela::bench {
namespace {

// Column-major for glLoadMatrixf.
void load_matrix(const Mat4& m) {
  float c[16];
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) c[col * 4 + row] = m.m[row][col];
  glLoadMatrixf(c);
}

struct GlMesh {
  GLuint vertex_buffer = 0, index_buffer = 0;
  GLsizei index_count = 0;
  bool lit = false;  // normals (lighting) instead of colours
};

class GlRenderer {
 public:
  explicit GlRenderer(RasterWorkload& w) : w_(w) {}

  bool init() {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           0,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) return fail("OSMesaCreateContextAttribs failed");
    const int width = w_.scene.image.width, height = w_.scene.image.height;
    pixels_.resize(size_t(width) * height * 4);
    if (!OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, width, height))
      return fail("OSMesaMakeCurrent failed");
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    renderer_ = renderer ? renderer : "?";
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glShadeModel(GL_SMOOTH);
    const Color bg = w_.scene.image.background;
    glClearColor(bg.x, bg.y, bg.z, 1);
    glClearDepth(1);
    for (const scene::Mesh& m : w_.scene.meshes) meshes_.push_back(upload(m));
    return true;
  }

  // One frame; the scene moved to `frame` first (untimed).
  double frame(int frame) {
    w_.animate(w_.scene, frame);
    const scene::FlattenResult flat = scene::flatten(w_.scene);
    const auto t0 = std::chrono::steady_clock::now();
    draw(flat);
    glFinish();
    const auto t1 = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::milli>(t1 - t0).count();
  }

  void check(int frame, GLuint& samples, GLuint& primitives) {
    w_.animate(w_.scene, frame);
    const scene::FlattenResult flat = scene::flatten(w_.scene);
    GLuint q[2];
    glGenQueries(2, q);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glBeginQuery(GL_PRIMITIVES_GENERATED, q[1]);
    draw(flat);
    glEndQuery(GL_PRIMITIVES_GENERATED);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &samples);
    glGetQueryObjectuiv(q[1], GL_QUERY_RESULT, &primitives);
    glDeleteQueries(2, q);
  }

  const std::string& renderer() const { return renderer_; }
  ~GlRenderer() {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }

 private:
  bool fail(const char* what) {
    std::fprintf(stderr, "candela-llvmpipe: %s\n", what);
    return false;
  }

  GlMesh upload(const scene::Mesh& m) {
    GlMesh g;
    g.lit = m.normals.size() == m.positions.size();
    std::vector<float> v;
    v.reserve(m.positions.size() * 6);
    for (size_t i = 0; i < m.positions.size(); ++i) {
      const Vec3 p = m.positions[i];
      const Vec3 a = g.lit ? m.normals[i] : (m.colors.size() > i ? m.colors[i] : Vec3{1, 1, 1});
      v.insert(v.end(), {p.x, p.y, p.z, a.x, a.y, a.z});
    }
    glGenBuffers(1, &g.vertex_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, g.vertex_buffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &g.index_buffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.index_buffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * sizeof(uint32_t)),
                 m.indices.data(), GL_STATIC_DRAW);
    g.index_count = static_cast<GLsizei>(m.indices.size());
    return g;
  }

  // The material as fixed-function state: candela's Phong with ks = 0 is
  //   ka * ambient * C + sum kd * max(0, N.L) * C * radiance,
  // which is GL's light model ambient (ka * ambient) times material ambient (C), plus light 0's
  // diffuse (radiance) times material diffuse (kd * C). Unlit: the vertex colour times C.
  void set_material(const scene::Material& m, bool lit) {
    const Color c = m.color;
    if (!lit || m.shading == scene::ShadingMode::Unlit) {
      glDisable(GL_LIGHTING);
      glEnableClientState(GL_COLOR_ARRAY);
      return;
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    // The workloads' lit materials are Phong (raster_workloads.cpp).
    const scene::PhongModel phong = m.phong() ? *m.phong() : scene::PhongModel{};
    const Color amb = w_.scene.ambient_light * phong.ka;
    const float model_ambient[4] = {amb.x, amb.y, amb.z, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    const float ambient[4] = {c.x, c.y, c.z, 1};
    const float diffuse[4] = {c.x * phong.kd, c.y * phong.kd, c.z * phong.kd, 1};
    const float zero[4] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, zero);
  }

  void draw(const scene::FlattenResult& flat) {
    const scene::Camera& cam = w_.scene.camera;
    const auto m =
        scene::camera_matrices(cam, float(w_.scene.image.width) / float(w_.scene.image.height));
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    load_matrix(m->clip_from_view);
    glMatrixMode(GL_MODELVIEW);
    // Directional lights in world space: GL moves positions by the modelview at glLightfv.
    load_matrix(m->view_from_world);
    int light = 0;
    for (const scene::Light& l : w_.scene.lights) {
      const auto* d = std::get_if<scene::DirectionalLight>(&l);
      if (!d || light >= 8) continue;
      const Vec3 to_light = -normalize(d->direction);
      const float pos[4] = {to_light.x, to_light.y, to_light.z, 0};
      const Color rad = d->color * d->intensity;
      const float diffuse[4] = {rad.x, rad.y, rad.z, 1}, zero[4] = {0, 0, 0, 1};
      const GLenum id = GL_LIGHT0 + GLenum(light++);
      glEnable(id);
      glLightfv(id, GL_POSITION, pos);
      glLightfv(id, GL_DIFFUSE, diffuse);
      glLightfv(id, GL_AMBIENT, zero);
      glLightfv(id, GL_SPECULAR, zero);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    for (const scene::Instance& inst : flat.instances) {
      const GlMesh& g = meshes_[inst.mesh];
      const scene::Material& mat = w_.scene.materials[inst.material];
      set_material(mat, g.lit);
      load_matrix(m->view_from_world * inst.world_from_object);
      glBindBuffer(GL_ARRAY_BUFFER, g.vertex_buffer);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.index_buffer);
      const auto stride = static_cast<GLsizei>(6 * sizeof(float));
      glVertexPointer(3, GL_FLOAT, stride, nullptr);
      if (g.lit) {
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
      } else {
        glDisableClientState(GL_NORMAL_ARRAY);
        glColorPointer(3, GL_FLOAT, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
        glColor3f(mat.color.x, mat.color.y, mat.color.z);
      }
      glDrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
    }
  }

  RasterWorkload& w_;
  OSMesaContext ctx_ = nullptr;
  std::vector<uint8_t> pixels_;
  std::vector<GlMesh> meshes_;
  std::string renderer_;
};

}  // namespace
}  // namespace candela::bench

int main(int argc, char** argv) {
  using namespace candela::bench;
  CLI::App cli{"candela-llvmpipe: the llvmpipe peer of candela-bench (answers on stdin)"};
  std::string workload = "mesh";
  WorkloadOptions o;
  cli.add_option("--workload", workload, "mesh, fill-btf, fill-ftb, setup");
  cli.add_option("--width", o.width)->check(CLI::Range(1, 16384));
  cli.add_option("--height", o.height)->check(CLI::Range(1, 16384));
  cli.add_option("--subdivide", o.subdivide)->check(CLI::Range(1, 16));
  cli.add_option("--data", o.data_dir, "folder of the shared test data");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;
  }
  const auto kind = parse_workload(workload);
  if (!kind || *kind == WorkloadKind::Helmet) {
    std::fprintf(stderr, "candela-llvmpipe: %s\n",
                 kind ? "the helmet workload has no GL version" : kind.error().to_string().c_str());
    return 2;
  }
  auto w = make_workload(*kind, o);
  if (!w) {
    std::fprintf(stderr, "candela-llvmpipe: %s\n", w.error().to_string().c_str());
    return 1;
  }
  GlRenderer gl(*w);
  if (!gl.init()) return 1;
  std::printf("ready %s\n", gl.renderer().c_str());
  std::fflush(stdout);
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::string cmd;
    in >> cmd;
    if (cmd == "frames") {
      int first = 0, count = 0;
      in >> first >> count;
      for (int f = 0; f < count; ++f) std::printf("%s%.4f", f ? " " : "", gl.frame(first + f));
      std::printf("\n");
    } else if (cmd == "check") {
      int frame = 0;
      in >> frame;
      GLuint samples = 0, primitives = 0;
      gl.check(frame, samples, primitives);
      std::printf("%u %u\n", samples, primitives);
    } else if (cmd == "quit") {
      break;
    } else {
      std::printf("error unknown command '%s'\n", cmd.c_str());
    }
    std::fflush(stdout);
  }
  return 0;
}
