// PNG writing: a valid image round-trips to a file with the PNG signature; bad images and
// unwritable paths are errors that name the path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/image_file.h"

namespace candela::io {
namespace {

namespace fs = std::filesystem;

TEST(ImageFile, WritesPng) {
  const fs::path file = fs::temp_directory_path() / "candela_test_write.png";
  fs::remove(file);
  Image8 im{4, 3, 3, std::vector<uint8_t>(4 * 3 * 3, 128)};
  auto r = write_png(file.string(), im);
  ASSERT_TRUE(r) << r.error().to_string();
  std::ifstream in(file, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  EXPECT_GT(fs::file_size(file), 8u);
}

TEST(ImageFile, ErrorsNameThePath) {
  Image8 im{4, 3, 3, std::vector<uint8_t>(4 * 3 * 3, 0)};
  auto unwritable = write_png("/nonexistent/dir/out.png", im);
  ASSERT_FALSE(unwritable);
  EXPECT_EQ(unwritable.error().file, "/nonexistent/dir/out.png");

  Image8 short_buffer{4, 3, 3, std::vector<uint8_t>(5, 0)};
  EXPECT_FALSE(write_png("/tmp/candela_never.png", short_buffer));
  Image8 empty{0, 0, 3, {}};
  EXPECT_FALSE(write_png("/tmp/candela_never.png", empty));
  Image8 two_channels{1, 1, 2, {0, 0}};
  EXPECT_FALSE(write_png("/tmp/candela_never.png", two_channels));
}

TEST(ImageFile, ReadBackIsExact) {
  const fs::path file = fs::temp_directory_path() / "candela_test_roundtrip.png";
  Image8 im{5, 2, 3, {}};
  for (int i = 0; i < 5 * 2 * 3; ++i) im.pixels.push_back(static_cast<uint8_t>(i * 7));
  ASSERT_TRUE(write_png(file.string(), im));
  auto back = read_png(file.string());
  ASSERT_TRUE(back) << back.error().to_string();
  EXPECT_EQ(back->width, 5);
  EXPECT_EQ(back->height, 2);
  EXPECT_EQ(back->pixels, im.pixels);
}

TEST(ImageFile, ReadingGarbageIsAnErrorNamingTheFile) {
  const fs::path file = fs::temp_directory_path() / "candela_test_garbage.png";
  std::ofstream(file) << "not a png";
  auto r = read_png(file.string());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().file, file.string());
  EXPECT_FALSE(read_png("/nonexistent/x.png"));
}

}  // namespace
}  // namespace candela::io
