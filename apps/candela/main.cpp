// The candela command line: parse arguments, then hand over to one subcommand.
//   candela render [SCENE] -o OUT.png [options]   (no scene: the built-in demo)
//   candela draw DRAWING.svg -o OUT.png [--width W --height H]
//   candela bench [--only mesh,fill,setup,trace,radiosity] [--threads 1,2]   (runs candela-bench)
// Exit status: 0 success, 1 bad input, 2 usage.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <new>

#include "bench_command.h"
#include "draw_command.h"
#include "render_command.h"

int main(int argc, char** argv) {
  using namespace candela::app;
  CLI::App cli{"candela: a CPU renderer"};
  cli.require_subcommand(1);

  RenderOptions ro;
  CLI::App* render = add_render_command(cli, ro);

  DrawOptions dopt;
  CLI::App* draw = add_draw_command(cli, dopt);

  // `candela bench ARGS` runs candela-bench (bench/) from this program's folder, so the
  // benchmarks' code stays out of the CLI.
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
  // The loaders refuse what would not fit their memory budget before allocating it; this is
  // the last resort for an allocation that fails anyway (the machine has less memory than the
  // budget): a message and exit 1, never an uncaught std::bad_alloc.
  try {
    if (render->parsed()) return run_render(ro);
    if (draw->parsed()) return run_draw(dopt);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "candela: out of memory (lower --max-memory below what this machine has)\n");
    return 1;
  }
  return run_bench_program(argv[0], bench->remaining());
}
