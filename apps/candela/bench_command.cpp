// candela bench: exec candela-bench with the same arguments (bench_command.h).
#include "bench_command.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace candela::app {

int run_bench_program(const char* argv0, const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) self = fs::absolute(argv0, ec);
  // Build tree: build/candela beside build/bench/candela-bench; installed: both
  // in bin/.
  fs::path program;
  for (const fs::path& p :
       {self.parent_path() / "candela-bench", self.parent_path() / "bench" / "candela-bench"})
    if (fs::exists(p, ec)) {
      program = p;
      break;
    }
  if (program.empty()) {
    std::fprintf(
        stderr, "candela: bench: candela-bench is not beside %s (build it with CANDELA_BENCH=ON)\n",
        self.string().c_str());
    return 1;
  }
  std::vector<std::string> owned{program.string()};
  owned.insert(owned.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : owned) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(owned[0].c_str(), argv.data());
  std::fprintf(stderr, "candela: bench: cannot run %s: %s\n", owned[0].c_str(),
               std::strerror(errno));
  return 1;
}

}  // namespace candela::app
