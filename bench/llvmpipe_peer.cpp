// The llvmpipe child process and its line protocol (llvmpipe_peer.h).
#include "llvmpipe_peer.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <sstream>

extern char** environ;

namespace candela::bench {

std::string find_llvmpipe_runner() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const std::filesystem::path runner = self.parent_path() / "candela-llvmpipe";
  return std::filesystem::exists(runner, ec) ? runner.string() : "";
}

Result<LlvmpipePeer> LlvmpipePeer::start(const std::string& runner,
                                         const std::vector<std::string>& args, int threads) {
  // A peer that dies must come back as an error from write(), not kill the benchmark.
  std::signal(SIGPIPE, SIG_IGN);
  int down[2], up[2];
  if (pipe(down) != 0 || pipe(up) != 0)
    return Error{runner, 0, std::string("pipe: ") + std::strerror(errno)};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, down[0], 0);
  posix_spawn_file_actions_adddup2(&fa, up[1], 1);
  posix_spawn_file_actions_addclose(&fa, down[1]);
  posix_spawn_file_actions_addclose(&fa, up[0]);
  std::vector<std::string> argv_s{runner};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_s;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "LP_NUM_THREADS=", 15) != 0) env_s.emplace_back(*e);
  env_s.push_back("LP_NUM_THREADS=" + std::to_string(threads));
  std::vector<char*> env;
  for (std::string& s : env_s) env.push_back(s.data());
  env.push_back(nullptr);
  LlvmpipePeer p;
  const int rc = posix_spawn(&p.pid_, runner.c_str(), &fa, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&fa);
  close(down[0]);
  close(up[1]);
  p.to_child_ = down[1];
  p.from_child_ = up[0];
  if (rc != 0) {
    p.pid_ = -1;
    return Error{runner, 0, std::string("cannot start: ") + std::strerror(rc)};
  }
  auto ready = p.request("");
  if (!ready) return ready.error();
  if (ready->rfind("ready ", 0) != 0) return Error{runner, 0, "unexpected greeting: " + *ready};
  p.renderer_ = ready->substr(6);
  return p;
}

LlvmpipePeer::LlvmpipePeer(LlvmpipePeer&& o) noexcept
    : pid_(o.pid_),
      to_child_(o.to_child_),
      from_child_(o.from_child_),
      renderer_(std::move(o.renderer_)),
      pending_(std::move(o.pending_)) {
  o.pid_ = -1, o.to_child_ = -1, o.from_child_ = -1;
}

LlvmpipePeer::~LlvmpipePeer() {
  if (to_child_ >= 0) {
    const char quit[] = "quit\n";
    [[maybe_unused]] const ssize_t n = write(to_child_, quit, sizeof quit - 1);
    close(to_child_);
  }
  if (from_child_ >= 0) close(from_child_);
  if (pid_ > 0) waitpid(pid_, nullptr, 0);
}

// Sends `line` (none when empty) and returns the child's next line of output.
Result<std::string> LlvmpipePeer::request(const std::string& line) {
  if (!line.empty()) {
    const std::string msg = line + "\n";
    if (write(to_child_, msg.data(), msg.size()) != static_cast<ssize_t>(msg.size()))
      return Error{"candela-llvmpipe", 0, "the peer stopped listening"};
  }
  for (;;) {
    const size_t nl = pending_.find('\n');
    if (nl != std::string::npos) {
      std::string out = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      return out;
    }
    char buf[4096];
    const ssize_t n = read(from_child_, buf, sizeof buf);
    if (n <= 0) return Error{"candela-llvmpipe", 0, "the peer exited (see its message above)"};
    pending_.append(buf, size_t(n));
  }
}

Result<std::vector<double>> LlvmpipePeer::frames(int first, int count) {
  auto reply = request("frames " + std::to_string(first) + " " + std::to_string(count));
  if (!reply) return reply.error();
  std::istringstream in(*reply);
  std::vector<double> ms;
  for (double v; in >> v;) ms.push_back(v);
  if (static_cast<int>(ms.size()) != count)
    return Error{"candela-llvmpipe", 0, "bad reply: " + *reply};
  return ms;
}

Result<LlvmpipePeer::Counts> LlvmpipePeer::check(int frame) {
  auto reply = request("check " + std::to_string(frame));
  if (!reply) return reply.error();
  std::istringstream in(*reply);
  Counts c;
  if (!(in >> c.samples_passed >> c.primitives_generated))
    return Error{"candela-llvmpipe", 0, "bad reply: " + *reply};
  return c;
}

}  // namespace candela::bench
