// Folder search for candela-bench (bench_paths.h).
#include "bench_paths.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace candela::bench {

std::string find_folder(const char* env_var, std::initializer_list<const char*> relative,
                        const char* argv0) {
  namespace fs = std::filesystem;
  if (const char* v = std::getenv(env_var); v && *v) return v;
  std::error_code ec;
  auto look_in = [&](const fs::path& base) -> std::string {
    for (const char* r : relative)
      if (fs::is_directory(base / r, ec)) return (base / r).lexically_normal().string();
    return {};
  };
  if (std::string f = look_in(fs::current_path(ec)); !f.empty()) return f;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) exe = fs::absolute(argv0, ec);
  for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (std::string f = look_in(dir); !f.empty()) return f;
    if (dir == dir.root_path()) break;
  }
  return {};
}

}  // namespace candela::bench
