// Hostile input, class by class, through the public loaders: files crafted here as an attacker
// or a careless pipeline would write them. Each is refused with an Error that names the file and
// the problem (the field and the number where there is one), or loads with a warning that says
// what was dropped and why; none allocates what the input merely declares.
//   1. endless or huge inputs and declared sizes the data does not back
//   2. scene graphs whose expansion explodes, many large shapes, one model named many times
//   3. values that would be undefined behaviour (1e300 as an integer)
//   4. files that must be refused (a NUL byte in JSON, HDR headers that lie, truncated maps)
//   5. references outside the scene's folder, in every format
//   6. silently wrong pictures (byte-order marks, ':' in folder names, misspelt keys, cameras
//      whose matrices overflow, absurd glTF aspect ratios)
//   7. messages: the automatic camera on huge coordinates, models whose every face is dropped
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/environment_file.h"
#include "io/exr_file.h"
#include "io/gltf.h"
#include "io/obj.h"
#include "io/radiosity_file.h"
#include "io/scene_file.h"
#include "io/svg.h"
#include "io/texture_file.h"
#include "io/views_file.h"

namespace candela::io {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("candela_hostile_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path write(const fs::path& p, const std::string& bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A glTF with one triangle primitive whose POSITION accessor is `accessor` (JSON), no buffers.
std::string gltf_with_accessor(const std::string& accessor, const std::string& extra = "") {
  return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "accessors": [)" +
         accessor + "]" + extra + "}";
}

// --- 1. Unbounded reads and allocations ------------------------------------------------------

TEST(HostileInput, EndlessStreamsAreRefusedByEveryReader) {
  const fs::path d = fresh_dir("endless");
  // The readers follow a symbolic link given on the command line, but still read only regular
  // files: each of these points at /dev/zero.
  for (const char* name : {"scene.json", "views.json", "solution.rad", "drawing.svg", "sky.hdr",
                           "model.obj", "model.gltf", "tex.png"})
    fs::create_symlink("/dev/zero", d / name);
  const auto refused = [&](const Error& e, const char* name) {
    EXPECT_EQ(e.file, (d / name).string());
    EXPECT_TRUE(has(e.message, "a device, only regular files are read")) << e.message;
  };
  refused(load_scene_file((d / "scene.json").string()).error(), "scene.json");
  refused(load_views_file((d / "views.json").string()).error(), "views.json");
  refused(load_radiosity((d / "solution.rad").string()).error(), "solution.rad");
  refused(load_svg((d / "drawing.svg").string()).error(), "drawing.svg");
  refused(load_environment_map((d / "sky.hdr").string()).error(), "sky.hdr");
  refused(load_scene_file((d / "model.obj").string()).error(), "model.obj");
  refused(load_scene_file((d / "model.gltf").string()).error(), "model.gltf");
  refused(load_texture((d / "tex.png").string(), true).error(), "tex.png");
}

TEST(HostileInput, MtllibThatIsADeviceIsRefused) {
  const fs::path d = fresh_dir("mtl_device");
  fs::create_symlink("/dev/zero", d / "zero.mtl");
  const fs::path obj = write(d / "m.obj", "mtllib zero.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  // The link leads out of the folder: refused by the folder rule...
  auto s = load_scene_file(obj.string());
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, obj.string());
  EXPECT_TRUE(has(s.error().message, "mtllib \"zero.mtl\": refused")) << s.error().message;
  // ...and, allowed out, by the regular-file rule.
  LoadOptions allow;
  allow.allow_outside_paths = true;
  auto a = load_scene_file(obj.string(), allow);
  ASSERT_FALSE(a);
  EXPECT_TRUE(has(a.error().to_string(), "zero.mtl: cannot read material file: a device"))
      << a.error().to_string();
}

TEST(HostileInput, FileSizeLimitRefusesBeforeReading) {
  const fs::path d = fresh_dir("size");
  const fs::path p = write(d / "scene.json", "{\"nodes\": []}" + std::string(4096, ' '));
  LoadOptions o;
  o.limits.max_file_bytes = 1024;
  auto s = load_scene_file(p.string(), o);
  ASSERT_FALSE(s);
  EXPECT_TRUE(has(s.error().message, "over the file size limit of 1.0 KiB")) << s.error().message;
}

// A PNG that is only its signature and header: IHDR for w x h, 8-bit RGB, and nothing else.
std::string png_header_only(uint32_t w, uint32_t h) {
  std::string png = "\x89PNG\r\n\x1a\n";
  const auto be32 = [&](uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) png += char((v >> s) & 0xff);
  };
  be32(13);
  png += "IHDR";
  be32(w);
  be32(h);
  png += std::string("\x08\x02\x00\x00\x00", 5);
  be32(0);  // CRC (not checked by the header reader)
  return png;
}

TEST(HostileInput, TextureHeadersAreCheckedAgainstDataAndLimits) {
  const fs::path d = fresh_dir("texture");
  // 8192^2 RGB needs at least 8192 * 8192 * 3 / 1032 bytes of deflate data; the file has 33.
  auto truncated = load_texture(write(d / "t.png", png_header_only(8192, 8192)).string(), true);
  ASSERT_FALSE(truncated);
  EXPECT_TRUE(has(truncated.error().message,
                  "PNG declares 8192x8192 pixels, which need at least 195083 bytes; it has 33"))
      << truncated.error().message;
  auto huge = load_texture(write(d / "h.png", png_header_only(16384, 16384)).string(), true);
  ASSERT_FALSE(huge);
  EXPECT_TRUE(has(huge.error().message, "16384x16384 is out of range (textures are at most 8192"))
      << huge.error().message;
  EXPECT_TRUE(huge.error().limit);
  // A real, tiny PNG that expands enormously: 2048^2 zeros compress to a few KiB.
  const std::string zeros = (d / "zeros.png").string();
  ASSERT_TRUE(write_png16(zeros, 2048, 2048, std::vector<uint16_t>(2048 * 2048, 0)));
  EXPECT_LT(fs::file_size(zeros), 64 * 1024u);
  Budget small(Limits{.max_memory_bytes = 64 * kMiB});
  auto expands = load_texture(zeros, true, &small);
  ASSERT_FALSE(expands);
  // 32 MiB of 16-bit RGBA from stb_image, 43 MiB of half-float texels with their mips, 16 MiB
  // for the mip build's float level 1 (117 MiB while texels were floats).
  EXPECT_TRUE(has(expands.error().message,
                  "texture of 2048x2048 pixels needs 91 MiB, over the "
                  "memory budget of 64 MiB"))
      << expands.error().message;
  Budget enough(Limits{.max_memory_bytes = 256 * kMiB});
  EXPECT_TRUE(load_texture(zeros, true, &enough));
}

// A PNG whose IDAT chunk declares 939 MB in a file of a few KiB: stb_image would allocate the
// declared length before reading it (found by fuzz_glb, input in tests/fuzz/regressions/glb/:
// 22 s and 1 GiB under ASan for a 4.7 KiB .glb).
TEST(HostileInput, PngChunkLongerThanTheFileIsRefusedBeforeDecoding) {
  const fs::path d = fresh_dir("png_chunk");
  const std::string good = (d / "good.png").string();
  ASSERT_TRUE(write_png16(good, 4, 4, std::vector<uint16_t>(16, 1000)));
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(load_texture(good, true));
  const size_t idat = bytes.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  const size_t at = idat - 4;  // the chunk starts with its length
  const std::string follow = std::to_string(bytes.size() - at - 12);
  bytes[at] = '\x38', bytes[at + 1] = '\x00', bytes[at + 2] = '\x00', bytes[at + 3] = '\x8b';
  const fs::path lying = write(d / "lying.png", bytes);
  auto tex = load_texture(lying.string(), true);
  ASSERT_FALSE(tex);
  EXPECT_EQ(tex.error().file, lying.string());
  EXPECT_TRUE(has(tex.error().message, "PNG chunk IDAT at byte " + std::to_string(at) +
                                           " declares 939524235 bytes; only " + follow +
                                           " follow (truncated or corrupt)"))
      << tex.error().message;
  // Cut inside a chunk's 12-byte frame.
  auto cut = load_texture(write(d / "cut.png", bytes.substr(0, at + 6)).string(), true);
  ASSERT_FALSE(cut);
  EXPECT_TRUE(has(cut.error().message, "PNG is cut short inside the chunk at byte " +
                                           std::to_string(at) + " (truncated?)"))
      << cut.error().message;
}

TEST(HostileInput, GltfAccessorCountsAreChargedBeforeAllocation) {
  const fs::path d = fresh_dir("gltf_count");
  // No bufferView: all zeros, of any count the file cares to declare.
  auto no_view = load_gltf(
      write(d / "a.gltf", gltf_with_accessor(
                              R"({"componentType": 5126, "count": 1099511627776, "type": "VEC3"})"))
          .string());
  ASSERT_FALSE(no_view);
  EXPECT_EQ(no_view.error().file, (d / "a.gltf").string());
  EXPECT_TRUE(has(no_view.error().message,
                  "meshes[0].primitives[0] POSITION: accessor 0 of count "
                  "1099511627776 needs 12 TiB, over the memory budget"))
      << no_view.error().message;
  // Sparse: a few substituted values over the same declared count.
  const std::string sparse =
      R"({"componentType": 5126, "count": 68719476736, "type": "VEC3", "sparse": {"count": 1,
          "indices": {"bufferView": 0, "componentType": 5125},
          "values": {"bufferView": 1}}})";
  const std::string views = R"(, "buffers": [{"byteLength": 16,
      "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAAAAAA=="}],
      "bufferViews": [{"buffer": 0, "byteLength": 4}, {"buffer": 0, "byteOffset": 4,
      "byteLength": 12}])";
  auto sp = load_gltf(write(d / "s.gltf", gltf_with_accessor(sparse, views)).string());
  ASSERT_FALSE(sp);
  EXPECT_TRUE(has(sp.error().message, "of count 68719476736 needs 768 GiB")) << sp.error().message;
}

// --- 2. Work that explodes -----------------------------------------------------------------

TEST(HostileInput, GltfDagIsCountedAndRefusedBeforeExpansion) {
  // 40 levels, each node naming the next twice: 2^40 paths to the one mesh.
  std::string nodes;
  for (int i = 0; i < 40; ++i)
    nodes += "{\"children\": [" + std::to_string(i + 1) + ", " + std::to_string(i + 1) + "]}, ";
  nodes += "{\"mesh\": 0}";
  const std::string accessor =
      R"({"componentType": 5126, "count": 3, "type": "VEC3", "bufferView": 0})";
  const std::string gltf =
      R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [)" + nodes +
      R"(], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "accessors": [)" +
      accessor + R"(], "buffers": [{"byteLength": 36,
      "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}]})";
  const fs::path p = write(fresh_dir("dag") / "dag.gltf", gltf);
  LoadStats stats;
  auto s = load_gltf(p.string(), {}, &stats);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, p.string());
  EXPECT_TRUE(has(s.error().message,
                  "expands to 1099511627776 instances (42 nodes, 1 meshes), "
                  "over the limit of 1048576 (--max-instances raises it)"))
      << s.error().message;
  // Through a JSON scene that names it, the same refusal.
  const fs::path scene = write(p.parent_path() / "s.json", R"({"nodes": [{"mesh": "dag.gltf"}]})");
  auto j = load_scene_file(scene.string());
  ASSERT_FALSE(j);
  EXPECT_TRUE(has(j.error().message, "expands to 1099511627776 instances")) << j.error().message;
}

TEST(HostileInput, ManyLargeShapesAreRefusedByTheBudget) {
  // Each distinct 1024 x 1024 sphere is charged (about 59 MiB) before it is built; the third
  // does not fit 128 MiB.
  std::string nodes;
  for (int i = 0; i < 64; ++i)
    nodes += std::string(i ? ", " : "") + R"({"shape": {"type": "sphere", "radius": )" +
             std::to_string(1 + i) + R"(, "segments": 1024, "rings": 1024}})";
  LoadOptions o;
  o.limits.max_memory_bytes = 128 * kMiB;
  auto s = parse_scene_json(R"({"nodes": [)" + nodes + "]}", "spheres.json", ".", o);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, "spheres.json");
  EXPECT_TRUE(has(s.error().message, "nodes[2].shape: sphere of 2105352 triangles needs"))
      << s.error().message;
  EXPECT_TRUE(has(s.error().message, "over the memory budget of 128 MiB")) << s.error().message;
  // The same sphere many times is one mesh, instanced.
  std::string same;
  for (int i = 0; i < 64; ++i)
    same += std::string(i ? ", " : "") +
            R"({"shape": {"type": "sphere", "radius": 1, "segments": 1024, "rings": 1024}})";
  auto one = parse_scene_json(R"({"nodes": [)" + same + "]}", "same.json", ".", o);
  ASSERT_TRUE(one) << one.error().to_string();
  EXPECT_EQ(one->meshes.size(), 1u);
}

TEST(HostileInput, AModelNamedManyTimesIsLoadedOnce) {
  const fs::path d = fresh_dir("instanced");
  write(d / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  std::string nodes;
  for (int i = 0; i < 1000; ++i) nodes += std::string(i ? ", " : "") + R"({"mesh": "tri.obj"})";
  LoadStats stats;
  auto s =
      load_scene_file(write(d / "s.json", R"({"nodes": [)" + nodes + "]}").string(), {}, &stats);
  ASSERT_TRUE(s) << s.error().to_string();
  EXPECT_EQ(s->meshes.size(), 1u);
  EXPECT_EQ(stats.instances, 1000u);
  EXPECT_EQ(stats.instanced_triangles, 1000u);
}

TEST(HostileInput, LongLoadsReportProgressAndCanBeCancelled) {
  const fs::path d = fresh_dir("cancel");
  const fs::path obj = write(d / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  std::vector<std::string> stages;
  LoadOptions o;
  o.progress = [&](const std::string& file, const char* stage, uint64_t done, uint64_t total) {
    EXPECT_EQ(file, obj.string());
    EXPECT_LT(done, total);
    stages.push_back(stage);
    return stages.size() < 3;  // cancel at the third report
  };
  auto s = load_scene_file(obj.string(), o);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, obj.string());
  EXPECT_EQ(s.error().message, "load cancelled (OBJ meshes)");
  EXPECT_EQ(stages, (std::vector<std::string>{"OBJ pre-pass", "OBJ parse", "OBJ meshes"}));
}

TEST(HostileInput, TriangleLimitCountsInstancedTriangles) {
  const fs::path d = fresh_dir("tri_limit");
  write(d / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  std::string nodes;
  for (int i = 0; i < 10; ++i) nodes += std::string(i ? ", " : "") + R"({"mesh": "tri.obj"})";
  LoadOptions o;
  o.limits.max_triangles = 9;
  auto s = load_scene_file(write(d / "s.json", R"({"nodes": [)" + nodes + "]}").string(), o);
  ASSERT_FALSE(s);
  EXPECT_TRUE(has(s.error().message, "expands to 10 triangles to draw")) << s.error().message;
  EXPECT_TRUE(has(s.error().message, "--max-triangles raises it")) << s.error().message;
}

// --- 3. Undefined behaviour ----------------------------------------------------------------

TEST(HostileInput, HugeGltfNumbersAreRefusedNotConverted) {
  const fs::path d = fresh_dir("gltf_ub");
  auto count = load_gltf(
      write(d / "c.gltf",
            gltf_with_accessor(R"({"componentType": 5126, "count": 1e300, "type": "VEC3"})"))
          .string());
  ASSERT_FALSE(count);
  EXPECT_TRUE(has(count.error().message,
                  "accessors[0].count: expected an integer >= 0, got 1e+300 (at most 2^53)"))
      << count.error().message;
  auto index =
      load_gltf(write(d / "i.gltf", gltf_with_accessor(
                                        R"({"componentType": 5126, "count": 3, "type": "VEC3",
                                  "bufferView": 3000000000})"))
                    .string());
  ASSERT_FALSE(index);
  EXPECT_TRUE(has(index.error().message,
                  "accessors[0].bufferView: expected an integer >= 0, got "
                  "3000000000 (at most 2147483647)"))
      << index.error().message;
}

TEST(HostileInput, TruncatedExrIsAnErrorAndLeaksNothing) {
  // (The sanitizer build runs this under LeakSanitizer: a leak fails the test.)
  const fs::path d = fresh_dir("exr");
  std::vector<ExrChannel> ch{{"R", {}}, {"G", {}}, {"B", {}}};
  for (int i = 0; i < 64 * 64; ++i)
    for (auto& c : ch) c.values.push_back(float(i % 97) * 0.25f);
  const std::string full = (d / "full.exr").string();
  ASSERT_TRUE(write_exr(full, 64, 64, ch));
  std::ifstream in(full, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (size_t keep : {bytes.size() / 2, bytes.size() - 7, size_t(40)}) {
    const fs::path cut = write(d / "cut.exr", bytes.substr(0, keep));
    auto m = load_environment_map(cut.string());
    ASSERT_FALSE(m) << keep;
    EXPECT_EQ(m.error().file, cut.string());
    EXPECT_TRUE(has(m.error().message, "OpenEXR")) << m.error().message;
  }
  auto whole = load_environment_map(full);
  ASSERT_TRUE(whole) << whole.error().to_string();
  EXPECT_EQ(whole->texels[5].x, 1.25f);
  // Pixel data that does not inflate, past a valid header and offset table: tinyexr has then
  // allocated every channel's plane (it leaked them all until decode_openexr told it the channel
  // count; found by fuzz_exr, input in tests/fuzz/regressions/exr/).
  std::string corrupt = bytes;
  for (size_t i = corrupt.size() - 200; i < corrupt.size(); ++i) corrupt[i] = '\x5a';
  auto bad = load_environment_map(write(d / "corrupt.exr", corrupt).string());
  ASSERT_FALSE(bad);
  EXPECT_TRUE(has(bad.error().message,
                  "cannot decode OpenEXR image: Invalid data found when "
                  "decoding pixels"))
      << bad.error().message;
}

// --- 4. Accepted when it must be refused ----------------------------------------------------

TEST(HostileInput, NulByteInJsonIsRefused) {
  const std::string text("{\"nodes\": []}\n\0{\"garbage\": ", 28);
  auto s = parse_scene_json(text, "nul.json", ".");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, "nul.json");
  EXPECT_EQ(s.error().line, 2);
  EXPECT_TRUE(has(s.error().message, "NUL byte at offset 14")) << s.error().message;
  const fs::path views = write(fresh_dir("nul") / "v.json", std::string("{\"views\": [{}]}\0", 16));
  auto v = load_views_file(views.string());
  ASSERT_FALSE(v);
  EXPECT_TRUE(has(v.error().message, "NUL byte at offset 15")) << v.error().message;
}

TEST(HostileInput, HdrThatLiesOrIsTruncatedIsRefused) {
  const fs::path d = fresh_dir("hdr");
  const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 256 +X 512\n";
  auto lie = load_environment_map(write(d / "lie.hdr", header + std::string(100, '\x01')).string());
  ASSERT_FALSE(lie);
  EXPECT_TRUE(has(lie.error().message, "100 bytes of pixel data cannot hold 512x256 pixels"))
      << lie.error().message;
  // A real run-length file cut short, and a flat one cut short.
  const std::string full = (d / "full.hdr").string();
  ASSERT_TRUE(write_hdr(full, 64, 32, std::vector<Color>(64 * 32, Color{0.5f, 1, 2})));
  std::ifstream in(full, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto cut = load_environment_map(write(d / "cut.hdr", bytes.substr(0, bytes.size() - 9)).string());
  ASSERT_FALSE(cut);
  EXPECT_TRUE(has(cut.error().message, "truncated")) << cut.error().message;
  std::string flat = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n";
  for (int i = 0; i < 7; ++i) flat += std::string("\x80\x80\x80\x81", 4);  // one pixel short
  auto short_flat = load_environment_map(write(d / "flat.hdr", flat).string());
  ASSERT_FALSE(short_flat);
  EXPECT_TRUE(has(short_flat.error().message, "cannot hold 4x2 pixels"))
      << short_flat.error().message;
  auto whole =
      load_environment_map(write(d / "ok.hdr", flat + std::string("\x80\x80\x80\x81", 4)).string());
  ASSERT_TRUE(whole) << whole.error().to_string();
  EXPECT_EQ(whole->texels[7].x, 1.0f);  // 128 * 2^(129 - 136)
  auto format = load_environment_map(
      write(d / "xyz.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\nabcd").string());
  ASSERT_FALSE(format);
  EXPECT_TRUE(has(format.error().message, "unsupported FORMAT=32-bit_rle_xyze"))
      << format.error().message;
}

TEST(HostileInput, SvgColoursAreParsedNotInjected) {
  EXPECT_TRUE(parse_svg_color("#ff8000"));
  EXPECT_TRUE(parse_svg_color("rgb(10%, 20, 30)"));
  EXPECT_TRUE(parse_svg_color("steelblue"));
  for (const char* bad : {"nonsense", "red'/><rect width='1' height='1' fill='blue", "#12",
                          "rgb(1, 2)", "", "url(#x)"})
    EXPECT_FALSE(parse_svg_color(bad)) << bad;
}

// --- 5. Reads outside the scene's folder ----------------------------------------------------

TEST(HostileInput, EveryReferenceStaysInTheFolder) {
  const fs::path d = fresh_dir("outside");
  write(d / "secret.mtl", "newmtl m\nKd 1 0 0\n");
  write(d / "secret.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const fs::path in = d / "scene";
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n";
  struct Case {
    fs::path file;
    std::string text, expected;
  } cases[] = {
      {in / "a.obj", "mtllib ../secret.mtl\n" + tri + "f 1 2 3\n",
       "mtllib \"../secret.mtl\": refused: it climbs out"},
      {in / "b.obj", "mtllib /etc/passwd\n" + tri + "f 1 2 3\n",
       "mtllib \"/etc/passwd\": refused: an absolute path"},
      {in / "c.obj", "mtllib c.mtl\nusemtl m\n" + tri + "f 1/1 2/2 3/3\n",
       "map_Kd \"../../etc/tex.png\": refused: it climbs out"},
      {in / "s1.json", R"({"nodes": [{"mesh": "../secret.obj"}]})",
       "nodes[0].mesh: \"../secret.obj\": refused: it climbs out"},
      {in / "s2.json", R"({"environment": {"map": "/etc/sky.hdr"}})",
       "environment.map: \"/etc/sky.hdr\": refused: an absolute path"},
      {in / "s3.json", R"({"nodes": [{"mesh": "link.obj"}]})",
       "nodes[0].mesh: \"link.obj\": refused: it leads outside the folder"},
  };
  write(in / "c.mtl", "newmtl m\nKd 1 1 1\nmap_Kd ../../etc/tex.png\n");
  fs::create_symlink(d / "secret.obj", in / "link.obj");
  for (const Case& c : cases) {
    write(c.file, c.text);
    auto s = load_scene_file(c.file.string());
    ASSERT_FALSE(s) << c.file;
    EXPECT_TRUE(has(s.error().to_string(), c.expected)) << s.error().to_string();
    EXPECT_TRUE(has(s.error().to_string(), c.file.string())) << s.error().to_string();
  }
  // Allowed, the escapes load (the texture that is not there becomes a warning).
  LoadOptions allow;
  allow.allow_outside_paths = true;
  for (const char* f : {"a.obj", "c.obj", "s1.json", "s3.json"}) {
    auto s = load_scene_file((in / f).string(), allow);
    EXPECT_TRUE(s) << f << ": " << s.error().to_string();
  }
}

TEST(HostileInput, GltfImageOutsideTheFolderFailsTheLoad) {
  const fs::path d = fresh_dir("gltf_image");
  write(d / "outside.png", png_header_only(2, 2));
  const std::string accessor =
      R"({"componentType": 5126, "count": 3, "type": "VEC3", "bufferView": 0})";
  const std::string extra = R"(, "buffers": [{"byteLength": 36,
      "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "images": [{"uri": "../outside.png"}], "textures": [{"source": 0}],
      "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}])";
  const fs::path p = write(d / "in" / "m.gltf", gltf_with_accessor(accessor, extra));
  auto s = load_gltf(p.string());
  ASSERT_FALSE(s);
  EXPECT_TRUE(has(s.error().message, "outside.png points outside the file's folder: refused"))
      << s.error().message;
}

// --- 6. Silently wrong pictures -------------------------------------------------------------

TEST(HostileInput, ByteOrderMarkDoesNotHideTheFirstVertex) {
  const fs::path d = fresh_dir("bom");
  const fs::path p = write(d / "bom.obj", "\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  scene::Scene s;
  LoadStats stats;
  auto node = add_obj(s, p.string(), scene::kNone, &stats);
  ASSERT_TRUE(node) << node.error().to_string();
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].triangle_count(), 1u);
  EXPECT_EQ(stats.faces_dropped, 0u);
  bool warned = false;
  for (const auto& w : stats.warnings) warned |= has(w, "byte-order mark");
  EXPECT_TRUE(warned);
}

TEST(HostileInput, ColonInTheFolderNameKeepsTheMtl) {
  const fs::path d = fresh_dir("colon") / "shot:v2";
  write(d / "m.mtl", "\xEF\xBB\xBFnewmtl red\nKd 1 0 0\n");
  const fs::path p =
      write(d / "m.obj", "mtllib m.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  scene::Scene s;
  LoadStats stats;
  auto node = add_obj(s, p.string(), scene::kNone, &stats);
  ASSERT_TRUE(node) << node.error().to_string();
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[1].name, "red");
  EXPECT_EQ(s.materials[1].color.x, 1.0f);
  EXPECT_EQ(s.materials[1].color.y, 0.0f);
  for (const auto& w : stats.warnings) EXPECT_FALSE(has(w, "m.mtl")) << w;
}

TEST(HostileInput, MisspeltKeysInViewsAreWarnedAbout) {
  const fs::path p = write(fresh_dir("views") / "v.json",
                           R"({"views": [{"eye": [0, 0, 5]}, {"eey": [1, 0, 5], "fov": 30}],
                               "veiws": []})");
  std::vector<std::string> warnings;
  auto v = load_views_file(p.string(), {}, &warnings);
  ASSERT_TRUE(v) << v.error().to_string();
  ASSERT_EQ(v->size(), 2u);
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_EQ(warnings[0], p.string() + ": veiws: unknown key ignored");
  EXPECT_EQ(warnings[1], p.string() + ": views[1].eey: unknown key ignored");
  EXPECT_EQ(warnings[2], p.string() + ": views[1].fov: unknown key ignored");
}

TEST(HostileInput, CamerasWhoseMatricesOverflowAreRefused) {
  auto planes = parse_scene_json(R"({"camera": {"near": 1e-30, "far": 3e38}})", "c.json", ".");
  ASSERT_FALSE(planes);
  EXPECT_EQ(planes.error().file, "c.json");
  EXPECT_TRUE(has(planes.error().message, "camera: its matrices overflow (near 1e-30, far 3e+38)"))
      << planes.error().message;
  auto far_eye =
      parse_scene_json(R"({"camera": {"eye": [1e30, 0, 0], "target": [0, 0, 0]}})", "e.json", ".");
  ASSERT_FALSE(far_eye);
  EXPECT_TRUE(has(far_eye.error().message, "camera: the eye is so far from the origin (1e+30)"))
      << far_eye.error().message;
  auto views = write(fresh_dir("overflow") / "v.json",
                     R"({"views": [{"eye": [0, 0, 5]}, {"near": 1e-30, "far": 3e38}]})");
  auto v = load_views_file(views.string());
  ASSERT_FALSE(v);
  EXPECT_TRUE(has(v.error().message, "views[1]: camera: its matrices overflow"))
      << v.error().message;
  // Ordinary far-away cameras (geographic coordinates, metres) still load.
  EXPECT_TRUE(parse_scene_json(
      R"({"camera": {"eye": [4e6, 5e6, 100], "target": [4e6, 5e6, 0], "up": [0, 1, 0],
          "far": 1000}})",
      "geo.json", "."));
}

TEST(HostileInput, AbsurdGltfAspectRatioIsIgnoredWithAWarning) {
  const std::string accessor =
      R"({"componentType": 5126, "count": 3, "type": "VEC3", "bufferView": 0})";
  const std::string gltf =
      R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0, 1]}],
      "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0, 0, 3]}],
      "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1,
                   "aspectRatio": 1e-30}}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "accessors": [)" +
      accessor + R"(], "buffers": [{"byteLength": 36,
      "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}]})";
  const fs::path p = write(fresh_dir("aspect") / "cam.gltf", gltf);
  LoadStats stats;
  auto s = load_gltf(p.string(), {}, &stats);
  ASSERT_TRUE(s) << s.error().to_string();
  EXPECT_EQ(s->image.width, 800);
  EXPECT_EQ(s->image.height, 600);
  bool warned = false;
  for (const auto& w : stats.warnings)
    warned |=
        has(w, "cameras[0].perspective.aspectRatio 1e-30 would make a 800x") && has(w, "ignored");
  EXPECT_TRUE(warned);
}

// --- 7. Messages --------------------------------------------------------------------------

TEST(HostileInput, AutomaticCameraOnHugeCoordinatesNamesTheFileAndCause) {
  const fs::path p = write(fresh_dir("huge") / "huge.obj",
                           "v -1e37 -1e37 0\nv 1e37 -1e37 0\nv 0 1e37 0\nf 1 2 3\n");
  auto s = load_scene_file(p.string());
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, p.string());
  EXPECT_TRUE(has(s.error().message,
                  "the automatic camera cannot frame the model: its bounds "
                  "(-1e+37, -1e+37, 0) to (1e+37, 1e+37, 0)"))
      << s.error().message;
}

TEST(HostileInput, ModelWhoseEveryFaceIsDroppedSaysWhy) {
  const fs::path p = write(fresh_dir("dropped") / "empty.obj",
                           "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\nf 1 2\nl 1 2\np 3\n");
  LoadStats stats;
  auto s = load_scene_file(p.string(), {}, &stats);
  ASSERT_TRUE(s) << s.error().to_string();
  EXPECT_EQ(stats.faces_bad_index, 1u);
  EXPECT_EQ(stats.faces_too_few_corners, 1u);
  EXPECT_EQ(stats.points_lines_dropped, 2u);
  bool said = false;
  for (const auto& w : stats.warnings)
    said |= w == p.string() +
                     ": nothing to draw: no triangles (dropped: 1 faces with bad indices, 1 faces "
                     "with fewer than 3 corners, 2 point or line elements (not drawn))";
  EXPECT_TRUE(said);
  LoadOptions strict;
  strict.strict = true;
  auto e = load_scene_file(p.string(), strict);
  ASSERT_FALSE(e);
  EXPECT_TRUE(has(e.error().message, "nothing to draw") && has(e.error().message, "--strict"))
      << e.error().message;
  // Strict refuses any dropped face, not only an empty model.
  const fs::path some =
      write(p.parent_path() / "some.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 7\n");
  EXPECT_TRUE(load_scene_file(some.string()));
  auto se = load_scene_file(some.string(), strict);
  ASSERT_FALSE(se);
  EXPECT_TRUE(has(se.error().message, "dropped 1 faces with bad indices (--strict)"))
      << se.error().message;
}

}  // namespace
}  // namespace candela::io
