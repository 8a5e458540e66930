// Running the candela program from a test: its exit status and its output (stdout and stderr
// together). CANDELA_BINARY is the program's path, defined by tests/CMakeLists.txt.
#pragma once
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace candela::test {

struct CliRun {
  int status = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line; status -1 when it did not exit normally.
inline CliRun run_program(const std::string& command_line) {
  CliRun r;
  const std::string cmd = command_line + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// Runs candela with these arguments.
inline CliRun run(const std::string& args) {
  return run_program(std::string(CANDELA_BINARY) + " " + args);
}

}  // namespace candela::test
