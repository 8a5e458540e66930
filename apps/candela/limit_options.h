// The resource-limit options both subcommands share: --max-memory SIZE (the memory budget of a
// load, e.g. 8G or 512M) and, for render, --max-instances N, --max-triangles N and --strict.
// The limits themselves, their defaults and reasons: candela/limits.h and docs/limits.md.
#pragma once
#include <candela/scene.h>

#include <CLI/CLI.hpp>

namespace candela::app {

void add_memory_option(CLI::App& cmd, LoadLimits& limits);
void add_scene_limit_options(CLI::App& cmd, LoadLimits& limits, bool& strict);

// "dropped: ..." and "graph: ..." lines of --stats for what a load dropped, expanded and used,
// and how long it took.
void print_load_stats(const LoadReport& load);

}  // namespace candela::app
