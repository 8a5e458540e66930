// The two rules every reader of io/ shares (io/file_access.h) and atomic output
// (io/atomic_write.h): only regular files are read, at most the file size limit, charged to the
// budget; references leave the referring file's folder (absolute, "..", a symbolic link) only
// with allow_outside; an output is replaced whole or not at all, and no temporary is left.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "io/atomic_write.h"
#include "io/file_access.h"

namespace candela::io {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("candela_access_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(FileAccess, ReadsRegularFilesAndChargesThem) {
  const fs::path d = fresh_dir("read");
  std::ofstream(d / "a.txt") << "hello";
  Budget b;
  auto text = read_file((d / "a.txt").string(), "scene file", b);
  ASSERT_TRUE(text) << text.error().to_string();
  EXPECT_EQ(*text, "hello");
  EXPECT_EQ(b.used(), 5u);
}

TEST(FileAccess, RefusesDevicesPipesAndFoldersByName) {
  Budget b;
  auto zero = read_file("/dev/zero", "scene file", b);
  ASSERT_FALSE(zero);
  EXPECT_EQ(zero.error().file, "/dev/zero");
  EXPECT_NE(zero.error().message.find("a device, only regular files are read"), std::string::npos)
      << zero.error().message;
  const fs::path d = fresh_dir("special");
  const std::string fifo = (d / "pipe").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  auto pipe = read_file(fifo, "views file", b);  // must not block waiting for a writer
  ASSERT_FALSE(pipe);
  EXPECT_NE(pipe.error().message.find("a pipe"), std::string::npos) << pipe.error().message;
  auto folder = read_file(d.string(), "texture", b);
  ASSERT_FALSE(folder);
  EXPECT_NE(folder.error().message.find("a folder"), std::string::npos);
  auto missing = read_file((d / "nope.json").string(), "scene file", b);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("cannot open scene file"), std::string::npos);
  EXPECT_EQ(b.used(), 0u);
}

TEST(FileAccess, FileSizeLimitAndBudgetComeBeforeReading) {
  const fs::path d = fresh_dir("limits");
  std::ofstream(d / "big.obj") << std::string(2000, 'v');
  Budget small_files(Limits{.max_file_bytes = 1000});
  auto big = read_file((d / "big.obj").string(), "OBJ file", small_files);
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().message.find("OBJ file is 2.0 KiB, over the file size limit of 1000 bytes"),
            std::string::npos)
      << big.error().message;
  Budget small_memory(Limits{.max_memory_bytes = 1500});
  auto over = read_file((d / "big.obj").string(), "OBJ file", small_memory);
  ASSERT_FALSE(over);
  EXPECT_TRUE(over.error().limit);
  EXPECT_NE(over.error().message.find("--max-memory"), std::string::npos) << over.error().message;
}

TEST(FileAccess, ReferencesStayInTheFolderUnlessAllowed) {
  const fs::path d = fresh_dir("refs");
  fs::create_directories(d / "scene" / "models");
  std::ofstream(d / "secret.txt") << "x";
  std::ofstream(d / "scene" / "models" / "m.obj") << "v 0 0 0";
  const std::string folder = (d / "scene").string(), referrer = (d / "scene" / "s.json").string();
  auto inside = resolve_reference(folder, "models/m.obj", false, referrer, "mesh");
  ASSERT_TRUE(inside) << inside.error().to_string();
  EXPECT_EQ(*inside, (d / "scene" / "models" / "m.obj").string());
  // "..": refused even when it comes back inside only through the parent.
  auto climb = resolve_reference(folder, "../secret.txt", false, referrer, "mesh");
  ASSERT_FALSE(climb);
  EXPECT_EQ(climb.error().file, referrer);
  EXPECT_NE(climb.error().message.find("mesh \"../secret.txt\": refused: it climbs out"),
            std::string::npos)
      << climb.error().message;
  EXPECT_NE(climb.error().message.find("--allow-outside-paths"), std::string::npos);
  EXPECT_TRUE(resolve_reference(folder, "models/../models/m.obj", false, referrer, "mesh"));
  auto absolute = resolve_reference(folder, "/etc/passwd", false, referrer, "mtllib");
  ASSERT_FALSE(absolute);
  EXPECT_NE(absolute.error().message.find("mtllib \"/etc/passwd\": refused: an absolute path"),
            std::string::npos)
      << absolute.error().message;
  // A symbolic link inside the folder that leads out of it, and one that stays in.
  fs::create_symlink(d / "secret.txt", d / "scene" / "link.txt");
  fs::create_symlink(d / "scene" / "models" / "m.obj", d / "scene" / "inner.obj");
  auto link = resolve_reference(folder, "link.txt", false, referrer, "map_Kd");
  ASSERT_FALSE(link);
  EXPECT_NE(link.error().message.find("through a symbolic link"), std::string::npos)
      << link.error().message;
  EXPECT_TRUE(resolve_reference(folder, "inner.obj", false, referrer, "mesh"));
  // Allowed: every one resolves, relative ones against the folder.
  EXPECT_EQ(*resolve_reference(folder, "../secret.txt", true, referrer, "mesh"),
            (d / "secret.txt").string());
  EXPECT_EQ(*resolve_reference(folder, "/etc/passwd", true, referrer, "mesh"), "/etc/passwd");
  EXPECT_FALSE(resolve_reference(folder, "", false, referrer, "mesh"));
}

TEST(FileAccess, NulBytesInTextAreRefusedWithTheirLine) {
  EXPECT_TRUE(check_text_has_no_nul("{}\n", "s.json"));
  const Status nul = check_text_has_no_nul(std::string("{\n}\n\0garbage", 12), "s.json");
  ASSERT_FALSE(nul);
  EXPECT_EQ(nul.error().line, 3);
  EXPECT_NE(nul.error().message.find("NUL byte at offset 4"), std::string::npos)
      << nul.error().message;
}

TEST(AtomicWrite, ReplacesTheWholeFileAndLeavesNoTemporary) {
  const fs::path d = fresh_dir("atomic");
  const fs::path out = d / "out.png";
  std::ofstream(out) << "old contents";
  ASSERT_TRUE(write_file_atomically(out.string(), "new", "PNG"));
  EXPECT_EQ(slurp(out), "new");
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(d)) files += e.is_regular_file(), (void)e;
  EXPECT_EQ(files, 1u);  // no .out.png.tmp-* left beside it
  // The permissions of a file fopen would create (0666 less the umask), not mkstemp's 0600.
  const mode_t mask = umask(022);
  umask(mask);
  EXPECT_EQ(fs::status(out).permissions(), fs::perms(0666 & ~mask));
}

TEST(AtomicWrite, FailureLeavesTheOldFileAndNoTemporary) {
  const fs::path d = fresh_dir("atomic_fail");
  auto missing = write_file_atomically((d / "no" / "dir" / "x.png").string(), "x", "PNG");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().file, (d / "no" / "dir" / "x.png").string());
  EXPECT_NE(missing.error().message.find("cannot write PNG"), std::string::npos);
  // The destination is a folder: rename fails, the temporary is removed.
  fs::create_directories(d / "taken.png");
  ASSERT_FALSE(write_file_atomically((d / "taken.png").string(), "x", "PNG"));
  size_t entries = 0;
  for (const auto& e : fs::directory_iterator(d)) entries += 1, (void)e;
  EXPECT_EQ(entries, 1u);
}

}  // namespace
}  // namespace candela::io
