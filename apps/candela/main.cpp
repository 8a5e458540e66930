// The candela command line: parse arguments, then hand over to one subcommand,
// each a client of the public API (include/candela).
//   candela render [SCENE] -o OUT.png [options]   (no scene: the built-in demo)
//   candela info FILE                             (what a scene or model holds)
//   candela draw DRAWING.svg -o OUT.png [--width W --height H]
//   candela bench [--only mesh,fill,setup,trace,radiosity] [--threads 1,2]
//   (runs candela-bench) candela --version
// Exit status: 0 success, 1 bad input, 2 usage.
#include <candela/version.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>
#include <string>

#include "bench_command.h"
#include "draw_command.h"
#include "info_command.h"
#include "render_command.h"

namespace {

constexpr const char* kCommands[] = {"render", "info", "draw", "bench"};

// Levenshtein distance, for "did you mean".
size_t distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// argv[1] that is neither an option nor a command: exit 2 with the commands and
// a suggestion.
int unknown_command(const std::string& word) {
  std::string best;
  size_t best_distance = 3;  // suggest only close spellings
  for (const char* c : kCommands)
    if (const size_t d = distance(word, c); d < best_distance) best = c, best_distance = d;
  std::fprintf(stderr,
               "candela: unknown command '%s'%s; the commands are render, info, draw and bench "
               "(candela --help)\n",
               word.c_str(), best.empty() ? "" : (" (did you mean '" + best + "'?)").c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace candela::app;
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const char* c : kCommands) known = known || std::strcmp(argv[1], c) == 0;
    if (!known) return unknown_command(argv[1]);
  }
  CLI::App cli{
      "candela: a CPU renderer (rasterizer, ray tracers, path and photon tracing, radiosity)"};
  cli.set_version_flag("--version", std::string("candela ") + candela::version() + "\n");
  cli.require_subcommand(1);

  RenderCommand render;
  CLI::App* render_cmd = add_render_command(cli, render);
  InfoCommand info;
  CLI::App* info_cmd = add_info_command(cli, info);
  DrawCommand draw;
  CLI::App* draw_cmd = add_draw_command(cli, draw);

  // `candela bench ARGS` runs candela-bench (bench/) from this program's
  // folder, so the benchmarks' code stays out of the CLI.
  auto* bench = cli.add_subcommand(
      "bench", "benchmarks (runs candela-bench; `candela bench --help` lists them)");
  bench->prefix_command();
  bench->set_help_flag();

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (render_cmd->parsed()) return run_render(render);
  if (info_cmd->parsed()) return run_info(info);
  if (draw_cmd->parsed()) return run_draw(draw);
  return run_bench_program(argv[0], bench->remaining());
}
