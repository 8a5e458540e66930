// glTF import on small files written here: strips and fans, non-indexed and interleaved (strided)
// buffers, the v flip, bounds checks, URIs outside the folder, required extensions, schema types,
// camera selection, KHR_lights_punctual, KHR_texture_transform and the default framing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/gltf.h"
#include "shading/texture.h"

namespace candela::io {
namespace {

namespace fs = std::filesystem;

std::string base64(const std::vector<uint8_t>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < in.size(); i += 3) {
    uint32_t v = uint32_t(in[i]) << 16 | (i + 1 < in.size() ? uint32_t(in[i + 1]) << 8 : 0) |
                 (i + 2 < in.size() ? in[i + 2] : 0);
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += i + 1 < in.size() ? k[v >> 6 & 63] : '=';
    out += i + 2 < in.size() ? k[v & 63] : '=';
  }
  return out;
}

template <class T>
void append(std::vector<uint8_t>& b, std::initializer_list<T> v) {
  for (T x : v) {
    uint8_t raw[sizeof(T)];
    std::memcpy(raw, &x, sizeof(T));
    b.insert(b.end(), raw, raw + sizeof(T));
  }
}

fs::path write(const std::string& name, const std::string& json) {
  const fs::path d = fs::temp_directory_path() / "candela_gltf_test";
  fs::create_directories(d);
  std::ofstream(d / name) << json;
  return d / name;
}

// Four vertices of a unit square, interleaved position (12 bytes) + uv (8 bytes), stride 20.
std::vector<uint8_t> square_buffer() {
  std::vector<uint8_t> b;
  const float v[4][5] = {{0, 0, 0, 0, 1}, {1, 0, 0, 1, 1}, {0, 1, 0, 0, 0}, {1, 1, 0, 1, 0}};
  for (const auto& r : v) append<float>(b, {r[0], r[1], r[2], r[3], r[4]});
  return b;
}

std::string square_gltf(int mode, const std::string& extra_top = "",
                        const std::string& nodes = "") {
  const std::vector<uint8_t> b = square_buffer();
  return R"({"asset": {"version": "2.0"}, )" + extra_top + R"("scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "name": "sq"})" +
         nodes + R"(],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "mode": )" +
         std::to_string(mode) + R"(}]}],
    "buffers": [{"byteLength": )" +
         std::to_string(b.size()) + R"(, "uri": "data:application/octet-stream;base64,)" +
         base64(b) + R"("}],
    "bufferViews": [{"buffer": 0, "byteLength": 80, "byteStride": 20}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                  {"bufferView": 0, "byteOffset": 12, "componentType": 5126, "count": 4, "type": "VEC2"}]})";
}

TEST(Gltf, StripFromAnInterleavedNonIndexedBufferWithVFlipped) {
  LoadStats stats;
  auto s = load_gltf(write("strip.gltf", square_gltf(5)).string(), {}, &stats);
  ASSERT_TRUE(s) << s.error().to_string();
  ASSERT_EQ(s->meshes.size(), 1u);
  const scene::Mesh& m = s->meshes[0];
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));  // both counter-clockwise
  ASSERT_EQ(m.uvs.size(), 4u);
  EXPECT_EQ(m.uvs[0].y, 0.0f);  // glTF v = 1 -> ours 0
  EXPECT_EQ(m.uvs[2].y, 1.0f);
  EXPECT_EQ(m.positions[3].x, 1.0f);
  EXPECT_EQ(m.normals.size(), 4u);  // computed
  EXPECT_NEAR(m.normals[0].z, 1.0f, 1e-6f);
  EXPECT_FALSE(s->lights.empty());   // default light
  EXPECT_GT(s->camera.eye.z, 0.5f);  // default framing from +z
}

TEST(Gltf, FanAndLinesSkipped) {
  auto fan = load_gltf(write("fan.gltf", square_gltf(6)).string());
  ASSERT_TRUE(fan) << fan.error().to_string();
  EXPECT_EQ(fan->meshes[0].indices, (std::vector<uint32_t>{1, 2, 0, 2, 3, 0}));
  LoadStats stats;
  auto lines = load_gltf(write("lines.gltf", square_gltf(1)).string(), {}, &stats);
  ASSERT_TRUE(lines);
  EXPECT_TRUE(lines->meshes.empty());
  bool warned = false;
  for (const auto& w : stats.warnings)
    warned |= w.find("line primitives skipped") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(Gltf, AccessorPastItsBufferViewIsRefused) {
  std::string j = square_gltf(4);
  j.replace(j.find("\"count\": 4, \"type\": \"VEC2\""), 26, "\"count\": 5, \"type\": \"VEC2\"");
  const fs::path p = write("overrun.gltf", j);
  auto s = load_gltf(p.string());
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, p.string());
  EXPECT_NE(s.error().message.find("overrun"), std::string::npos) << s.error().message;
}

TEST(Gltf, UriOutsideTheFolderIsRefusedUnlessAllowed) {
  const fs::path d = fs::temp_directory_path() / "candela_gltf_test";
  fs::create_directories(d / "inner");
  const std::vector<uint8_t> b = square_buffer();
  std::ofstream(d / "outside.bin", std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data()), long(b.size()));
  std::string j = square_gltf(4);
  const size_t at = j.find("\"uri\": \"");
  j.replace(at, j.find('"', at + 8) + 1 - at, "\"uri\": \"../outside.bin\"");
  std::ofstream(d / "inner" / "out.gltf") << j;
  const std::string p = (d / "inner" / "out.gltf").string();
  auto refused = load_gltf(p);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("outside"), std::string::npos) << refused.error().message;
  LoadOptions allow;
  allow.allow_outside_paths = true;
  auto ok = load_gltf(p, allow);
  ASSERT_TRUE(ok) << ok.error().to_string();
  EXPECT_EQ(ok->meshes.size(), 1u);
}

TEST(Gltf, RequiredExtensionsRefusedOptionalOnesWarn) {
  auto req = load_gltf(
      write(
          "req.gltf",
          square_gltf(
              4,
              R"("extensionsUsed": ["EXT_meshopt_compression"], "extensionsRequired": ["EXT_meshopt_compression"], )"))
          .string());
  ASSERT_FALSE(req);
  EXPECT_NE(req.error().message.find("EXT_meshopt_compression"), std::string::npos);
  LoadStats stats;
  auto opt =
      load_gltf(write("opt.gltf",
                      square_gltf(4, R"("extensionsUsed": ["EXT_foo", "KHR_texture_transform"], )"))
                    .string(),
                {}, &stats);
  ASSERT_TRUE(opt);
  size_t n = 0;
  for (const auto& w : stats.warnings) n += w.find("EXT_foo") != std::string::npos;
  EXPECT_EQ(n, 1u);
}

// tinygltf would skip each of these properties and draw its default; the schema check refuses
// the file and names the JSON path.
TEST(Gltf, WronglyTypedPropertiesAreRefusedNamingTheirPath) {
  struct Case {
    std::string from, to, path;
  } cases[] = {
      {R"("mode": 4)", R"("mode": -4)",
       "meshes[0].primitives[0].mode: expected an integer >= 0, got -4"},
      {R"("scenes": [{"nodes": [0]}])", R"("scenes": {"nodes": [0]})",
       "scenes: expected an array, got an object"},
      {R"("name": "sq")", R"("name": 7)", "nodes[0].name: expected a string, got 7"},
      {R"("mesh": 0)", R"("mesh": 0, "translation": [1, 2])",
       "nodes[0].translation: expected 3 elements, got 2"},
      {R"("count": 4, "type": "VEC3")", R"("count": "4", "type": "VEC3")",
       "accessors[0].count: expected an integer >= 0, got the string \"4\""},
      {R"({"version": "2.0"})", R"({"generator": "x"})",
       "asset: missing the required property \"version\""},
      {R"("buffer": 0, "byteLength": 80)", R"("buffer": 0, "byteOffset": 8, "byteLength": 80)",
       "bufferViews[0]: bytes 8 .. 88 run past the end of buffers[0] (byteLength 80)"},
      {R"("buffer": 0,)", R"("buffer": 3,)",
       "bufferViews[0].buffer: 3 names no buffer (the file has 1)"},
  };
  for (const Case& c : cases) {
    std::string j = square_gltf(4);
    ASSERT_NE(j.find(c.from), std::string::npos) << c.from;
    j.replace(j.find(c.from), c.from.size(), c.to);
    const fs::path p = write("schema.gltf", j);
    auto s = load_gltf(p.string());
    ASSERT_FALSE(s) << c.to;
    EXPECT_EQ(s.error().file, p.string());
    EXPECT_NE(s.error().message.find(c.path), std::string::npos) << s.error().message;
  }
  // Integral floats are integers, unknown properties and extras are allowed.
  std::string j = square_gltf(4);
  j.replace(j.find(R"("mode": 4)"), 9, R"("mode": 4.0, "extras": [1], "somethingNew": {"a": 1})");
  auto ok = load_gltf(write("schema_ok.gltf", j).string());
  EXPECT_TRUE(ok) << ok.error().to_string();
}

// A .glb whose image is a buffer view running past its buffer: tinygltf hands the image loader
// `byteLength` bytes from inside the buffer unchecked (a heap overflow found by fuzz_glb; input in
// tests/fuzz/regressions/glb/), so the view's range is refused first.
TEST(Gltf, ImageViewPastItsBufferIsRefusedInAGlb) {
  std::string json = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 8}],
    "bufferViews": [{"buffer": 0, "byteOffset": 4, "byteLength": 100000}],
    "images": [{"bufferView": 0, "mimeType": "image/png"}]})";
  while (json.size() % 4) json += ' ';
  std::vector<uint8_t> glb{'g', 'l', 'T', 'F'};
  append<uint32_t>(glb, {2, uint32_t(12 + 8 + json.size() + 8 + 8), uint32_t(json.size())});
  glb.insert(glb.end(), {'J', 'S', 'O', 'N'});
  glb.insert(glb.end(), json.begin(), json.end());
  append<uint32_t>(glb, {8, 0x004E4942u});
  append<uint8_t>(glb, {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
  const fs::path p = write("view_past_buffer.glb", std::string(glb.begin(), glb.end()));
  auto s = load_gltf(p.string());
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, p.string());
  EXPECT_NE(s.error().message.find("bufferViews[0]: bytes 4 .. 100004 run past the end of "
                                   "buffers[0] (byteLength 8)"),
            std::string::npos)
      << s.error().message;
}

TEST(Gltf, CamerasByNameOrIndexAndLights) {
  const std::string top = R"("extensionsUsed": ["KHR_lights_punctual"],
    "extensions": {"KHR_lights_punctual": {"lights": [{"type": "spot", "intensity": 2, "spot": {"outerConeAngle": 0.5}}]}},
    "cameras": [{"name": "wide", "type": "perspective", "perspective": {"yfov": 1.0, "znear": 0.1, "aspectRatio": 2.0}},
                {"name": "top", "type": "orthographic", "orthographic": {"xmag": 2, "ymag": 1, "znear": 0.01, "zfar": 50}}], )";
  const std::string nodes = R"(, {"camera": 0, "translation": [0, 0, 5]},
    {"camera": 1, "translation": [0, 10, 0], "rotation": [-0.7071068, 0, 0, 0.7071068]},
    {"translation": [1, 2, 3], "extensions": {"KHR_lights_punctual": {"light": 0}}})";
  std::string j = square_gltf(4, top, nodes);
  j.replace(j.find("\"nodes\": [0]"), 12, "\"nodes\": [0, 1, 2, 3]");
  const std::string p = write("cams.gltf", j).string();
  auto first = load_gltf(p);
  ASSERT_TRUE(first) << first.error().to_string();
  EXPECT_NEAR(first->camera.eye.z, 5, 1e-5f);
  EXPECT_NEAR(first->camera.fov_y_deg, 1.0f * 180 / kPi, 1e-3f);
  EXPECT_EQ(first->image.height, first->image.width / 2);
  ASSERT_EQ(first->lights.size(), 1u);
  const auto* spot = std::get_if<scene::SpotLight>(&first->lights[0]);
  ASSERT_NE(spot, nullptr);
  EXPECT_NEAR(spot->position.y, 2, 1e-5f);
  EXPECT_NEAR(spot->direction.z, -1, 1e-5f);
  EXPECT_NEAR(spot->outer_angle_deg, 0.5f * 180 / kPi, 1e-3f);
  LoadOptions o;
  o.camera = "top";
  auto top_cam = load_gltf(p, o);
  ASSERT_TRUE(top_cam);
  EXPECT_EQ(top_cam->camera.projection, scene::Projection::Orthographic);
  EXPECT_NEAR(top_cam->camera.ortho_height, 2, 1e-6f);
  EXPECT_NEAR(top_cam->camera.target.y, 9, 1e-4f);  // looks down -y
  o.camera = "1";
  auto by_index = load_gltf(p, o);
  ASSERT_TRUE(by_index);
  EXPECT_EQ(by_index->camera.projection, scene::Projection::Orthographic);
  o.camera = "nope";
  auto none = load_gltf(p, o);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("nope"), std::string::npos);
}

TEST(Gltf, TextureTransformIsConvertedToVUp) {
  // KHR_texture_transform on glTF uv, then the v flip, must equal the v flip, then our transform.
  const float r = 0.3f, sx = 2, sy = 3, tx = 0.1f, ty = 0.2f;
  scene::UvTransform ours;
  ours.rotation = -r;
  ours.scale = {sx, sy};
  ours.offset = {tx - std::sin(r) * sy, 1 - ty - std::cos(r) * sy};
  for (Vec2 g : {Vec2{0, 0}, Vec2{0.25f, 0.75f}, Vec2{1, 0.5f}}) {
    const float x = g.x * sx, y = g.y * sy;
    const Vec2 gt{std::cos(r) * x - std::sin(r) * y + tx, std::sin(r) * x + std::cos(r) * y + ty};
    const Vec2 mine = shading::apply_uv_transform(ours, {g.x, 1 - g.y});
    EXPECT_NEAR(mine.x, gt.x, 1e-5f);
    EXPECT_NEAR(mine.y, 1 - gt.y, 1e-5f);
  }
}

}  // namespace
}  // namespace candela::io
