// AOV file writers: the EXR round-trips through tinyexr's loader with its named channels, the
// .npy header bytes are NumPy's, and the 16-bit PNG decodes to the same values with stb_image.
#include <gtest/gtest.h>
#include <stb/stb_image.h>  // libstb; linked through candela_io
#include <tinyexr.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "io/exr_file.h"

namespace candela::io {
namespace {

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("candela_test_" + name)).string();
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Exr, RoundTripsNamedChannels) {
  const int w = 5, h = 3;
  std::vector<ExrChannel> ch = {{"normal.X", {}}, {"depth.Z", {}}, {"normal.Y", {}}};
  for (int i = 0; i < w * h; ++i) {
    ch[0].values.push_back(float(i) * 0.5f);
    ch[1].values.push_back(1.0f / float(i + 1));
    ch[2].values.push_back(-float(i));
  }
  const std::string path = temp("aov.exr");
  auto ok = write_exr(path, w, h, ch);
  ASSERT_TRUE(ok) << ok.error().to_string();

  EXRVersion version;
  ASSERT_EQ(ParseEXRVersionFromFile(&version, path.c_str()), TINYEXR_SUCCESS);
  EXRHeader header;
  InitEXRHeader(&header);
  const char* err = nullptr;
  ASSERT_EQ(ParseEXRHeaderFromFile(&header, &version, path.c_str(), &err), TINYEXR_SUCCESS);
  EXRImage image;
  InitEXRImage(&image);
  ASSERT_EQ(LoadEXRImageFromFile(&image, &header, path.c_str(), &err), TINYEXR_SUCCESS);
  ASSERT_EQ(header.num_channels, 3);
  EXPECT_EQ(image.width, w);
  EXPECT_EQ(image.height, h);
  for (int c = 0; c < header.num_channels; ++c) {
    const std::string name = header.channels[c].name;
    const ExrChannel* src = nullptr;
    for (const ExrChannel& s : ch)
      if (s.name == name) src = &s;
    ASSERT_NE(src, nullptr) << name;
    ASSERT_EQ(header.pixel_types[c], TINYEXR_PIXELTYPE_FLOAT);
    const float* data = reinterpret_cast<const float*>(image.images[c]);
    for (int i = 0; i < w * h; ++i) EXPECT_EQ(data[i], src->values[size_t(i)]) << name << " " << i;
  }
  EXPECT_EQ(std::string(header.channels[0].name), "depth.Z");  // sorted
  FreeEXRImage(&image);
  FreeEXRHeader(&header);
  std::filesystem::remove(path);
}

TEST(Exr, RefusesBadInput) {
  EXPECT_FALSE(write_exr(temp("bad.exr"), 2, 2, {{"a", {1, 2, 3}}}));
  EXPECT_FALSE(write_exr(temp("bad.exr"), 2, 2, {}));
  EXPECT_FALSE(write_exr(temp("bad.exr"), 1, 1, {{"a", {1}}, {"a", {2}}}));
  auto e = write_exr("/nonexistent-folder/x.exr", 1, 1, {{"a", {1}}});
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().file, "/nonexistent-folder/x.exr");
}

TEST(Npy, HeaderBytesAndData) {
  const std::string path = temp("a.npy");
  ASSERT_TRUE(write_npy(path, std::vector<float>{1, 2, 3, 4, 5, 6}, {2, 3}));
  const std::string b = bytes_of(path);
  ASSERT_GE(b.size(), 10u);
  EXPECT_EQ(b.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const size_t len = size_t(uint8_t(b[8])) | size_t(uint8_t(b[9])) << 8;
  EXPECT_EQ((10 + len) % 64, 0u);
  const std::string header = b.substr(10, len);
  EXPECT_EQ(header.find("{'descr': '<f4', 'fortran_order': False, 'shape': (2,3), }"), 0u)
      << header;
  EXPECT_EQ(header.back(), '\n');
  ASSERT_EQ(b.size(), 10 + len + 6 * 4);
  float v[6];
  std::memcpy(v, b.data() + 10 + len, sizeof v);
  EXPECT_EQ(v[0], 1.0f);
  EXPECT_EQ(v[5], 6.0f);

  ASSERT_TRUE(write_npy(path, std::vector<uint32_t>{7, 8}, {2}));
  EXPECT_NE(bytes_of(path).find("'descr': '<u4', 'fortran_order': False, 'shape': (2,), }"),
            std::string::npos);
  ASSERT_TRUE(write_npy(path, std::vector<uint16_t>{7, 8, 9, 10}, {2, 2, 1}));
  EXPECT_NE(bytes_of(path).find("'descr': '<u2', 'fortran_order': False, 'shape': (2,2,1), }"),
            std::string::npos);
  EXPECT_FALSE(write_npy(path, std::vector<float>{1, 2, 3}, {2, 2}));
  std::filesystem::remove(path);
}

TEST(Png16, DecodesToTheSameValues) {
  const int w = 7, h = 4;
  std::vector<uint16_t> v;
  for (int i = 0; i < w * h; ++i) v.push_back(uint16_t(i * 2339 + (i % 3) * 257));
  v[0] = 65535;
  const std::string path = temp("ids.png");
  auto ok = write_png16(path, w, h, v);
  ASSERT_TRUE(ok) << ok.error().to_string();
  int rw = 0, rh = 0, n = 0;
  ASSERT_TRUE(stbi_is_16_bit(path.c_str()));
  stbi_us* px = stbi_load_16(path.c_str(), &rw, &rh, &n, 1);
  ASSERT_NE(px, nullptr) << stbi_failure_reason();
  EXPECT_EQ(rw, w);
  EXPECT_EQ(rh, h);
  EXPECT_EQ(n, 1);
  for (int i = 0; i < w * h; ++i) EXPECT_EQ(px[i], v[size_t(i)]) << i;
  stbi_image_free(px);
  EXPECT_FALSE(write_png16(path, 2, 2, {1, 2, 3}));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace candela::io
