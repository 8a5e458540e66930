// Checked file reading and the folder rule for references (see file_access.h). The file is
// opened once (O_NONBLOCK, so that opening a FIFO cannot hang) and checked with fstat on that
// descriptor, so a file swapped between the check and the read cannot slip past the checks.
#include "io/file_access.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace candela::io {
namespace {

namespace fs = std::filesystem;

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a pipe";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

Result<std::string> read_file(const std::string& path, const std::string& what, Budget& budget) {
  Fd f;
  f.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (f.fd < 0) return Error{path, 0, "cannot open " + what + " (" + std::strerror(errno) + ")"};
  struct stat st;
  if (::fstat(f.fd, &st) != 0)
    return Error{path, 0, "cannot read " + what + " (" + std::strerror(errno) + ")"};
  if (!S_ISREG(st.st_mode))
    return Error{
        path, 0,
        "cannot read " + what + ": " + kind_of(st.st_mode) + ", only regular files are read"};
  const uint64_t size = static_cast<uint64_t>(st.st_size);
  const uint64_t cap = budget.limits().max_file_bytes;
  if (size > cap)
    return Error{
        path, 0,
        what + " is " + format_bytes(size) + ", over the file size limit of " + format_bytes(cap)};
  if (auto ok = budget.charge(size, path, what + " contents"); !ok) return ok.error();
  std::string bytes(size, '\0');
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(f.fd, bytes.data() + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return Error{path, 0, "cannot read " + what + " (" + std::strerror(errno) + ")"};
    if (n == 0) break;  // shrank while being read: what is there is what we have
    done += size_t(n);
  }
  bytes.resize(done);
  return bytes;
}

bool is_inside(const std::string& folder, const std::string& path) {
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) return false;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return false;
  auto r = root.begin(), i = p.begin();
  for (; r != root.end(); ++r, ++i) {
    if (r->empty()) continue;  // a trailing separator
    if (i == p.end() || *i != *r) return false;
  }
  return true;
}

Result<std::string> resolve_reference(const std::string& base_dir, const std::string& name,
                                      bool allow_outside, const std::string& referrer,
                                      const std::string& key) {
  const fs::path p(name);
  const fs::path folder = base_dir.empty() ? fs::path(".") : fs::path(base_dir);
  const std::string resolved =
      p.is_absolute() ? p.lexically_normal().string() : (folder / p).lexically_normal().string();
  if (allow_outside) return resolved;
  const auto refuse = [&](const std::string& why) {
    return Error{referrer, 0,
                 key + " \"" + name + "\": refused: " + why + " (--allow-outside-paths allows it)"};
  };
  if (name.empty()) return Error{referrer, 0, key + ": empty file name"};
  if (p.is_absolute()) return refuse("an absolute path");
  const fs::path rel = p.lexically_normal();
  if (!rel.empty() && *rel.begin() == "..")
    return refuse("it climbs out of the folder of " + referrer);
  if (!is_inside(folder.string(), resolved))
    return refuse("it leads outside the folder of " + referrer + " through a symbolic link");
  return resolved;
}

Status check_text_has_no_nul(const std::string& text, const std::string& path) {
  const size_t nul = text.find('\0');
  if (nul == std::string::npos) return {};
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + long(nul), '\n'));
  return Error{path, line,
               "a NUL byte at offset " + std::to_string(nul) + " (not a text file, or corrupt)"};
}

std::string folder_of(const std::string& path) {
  const std::string dir = fs::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
}

}  // namespace candela::io
