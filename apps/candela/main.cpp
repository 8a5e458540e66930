// The candela command line: parse arguments, then hand over to one subcommand.
//   candela render [SCENE] -o OUT.png [options]   (no scene: the built-in demo)
//   candela draw DRAWING.svg -o OUT.png [--width W --height H]
//   candela bench [--only mesh,fill,setup,trace,radiosity] [--threads 1,2]
// Exit status: 0 success, 1 bad input, 2 usage.
#include <CLI/CLI.hpp>

#include "commands.h"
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

  BenchOptions bo;
  auto* bench = cli.add_subcommand("bench", "benchmarks: mesh (bunny), fill, setup (rasterizer); trace (ray tracer); radiosity (Cornell solve); gi (opt-in)");
  bench->add_option("--only", bo.only, "benchmarks to run: mesh, fill, setup, trace, radiosity; opt-in: trace-verify, gi (or gi-path, gi-rms, gi-photon)")->delimiter(',');
  bench->add_option("--threads", bo.threads, "thread counts")->delimiter(',')->check(CLI::PositiveNumber);
  bench->add_option("--frames", bo.frames, "measured frames (median reported)")->check(CLI::PositiveNumber);
  bench->add_option("--warmup", bo.warmup, "frames before measuring")->check(CLI::NonNegativeNumber);
  bo.data_dir = CANDELA_DEFAULT_DATA;
  bench->add_option("--data", bo.data_dir, "folder of the shared test data (meshes/)")->capture_default_str();
  bo.examples_dir = CANDELA_DEFAULT_EXAMPLES;
  bench->add_option("--examples", bo.examples_dir, "folder of the example scenes (gi)")->capture_default_str();
  bench->add_option("--gi-reference-spp", bo.gi_reference_spp, "gi-rms: samples per pixel of the reference")
      ->check(CLI::Range(16, 1 << 20));

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (render->parsed()) return run_render(ro);
  if (draw->parsed()) return run_draw(dopt);
  return run_bench(bo);
}
