// Atomic file replacement (see atomic_write.h): open(O_CREAT | O_EXCL) on a random name beside
// the destination (mode 0666 less the umask, as fopen would give), write, fsync, rename.
#include "io/atomic_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

namespace candela::io {

Status write_file_atomically(const std::string& path, std::string_view bytes,
                             const std::string& what) {
  namespace fs = std::filesystem;
  const fs::path dest(path);
  const fs::path folder = dest.parent_path().empty() ? fs::path(".") : dest.parent_path();
  std::random_device entropy;
  int fd = -1;
  std::string temp;
  for (int attempt = 0; attempt < 16 && fd < 0; ++attempt) {
    char suffix[24];
    std::snprintf(suffix, sizeof suffix, ".tmp-%08x", unsigned(entropy()));
    // Built by appends: GCC 12 at -O3 warns falsely (-Wrestrict) on "." + string + suffix.
    std::string name = ".";
    name += dest.filename().string();
    name += suffix;
    temp = (folder / name).string();
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0)
    return Error{
        path, 0,
        "cannot write " + what + " (" + std::strerror(errno) + "; unwritable or missing folder?)"};
  const auto fail = [&](const char* stage) {
    const int e = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    return Error{
        path, 0,
        "cannot write " + what + ": " + stage + " failed (" + std::strerror(e) + "; disk full?)"};
  };
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return fail("write");
    done += size_t(n);
  }
  if (::fsync(fd) != 0) return fail("fsync");
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(temp.c_str());
    return Error{path, 0, "cannot write " + what + " (" + std::strerror(e) + ")"};
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(temp.c_str());
    return Error{path, 0, "cannot write " + what + " (rename: " + std::strerror(e) + ")"};
  }
  return {};
}

}  // namespace candela::io
