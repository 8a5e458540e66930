// Resource-limit options (see limit_options.h).
#include "limit_options.h"

#include <cstdio>

namespace candela::app {

void add_memory_option(CLI::App& cmd, LoadLimits& limits) {
  cmd.add_option_function<std::string>(
         "--max-memory",
         [&limits](const std::string& v) {
           const auto bytes = parse_byte_size(v);
           if (!bytes)
             throw CLI::ValidationError("--max-memory",
                                        "expected a size such as 8G, 512M or 1000000, got " + v);
           limits.max_memory_bytes = *bytes;
         },
         "memory budget of a load (inputs that declare more are refused), e.g. 8G; default " +
             format_byte_size(LoadLimits{}.max_memory_bytes))
      ->type_name("SIZE");
}

void add_scene_limit_options(CLI::App& cmd, LoadLimits& limits, bool& strict) {
  add_memory_option(cmd, limits);
  cmd.add_option("--max-instances", limits.max_instances,
                 "most instances the scene graph may expand to (default " +
                     std::to_string(LoadLimits{}.max_instances) + ")")
      ->check(CLI::Range(uint64_t{1}, LoadLimits::kInstancesCeiling));
  cmd.add_option("--max-triangles", limits.max_triangles,
                 "most triangles the expanded scene may draw (default " +
                     std::to_string(LoadLimits{}.max_triangles) + ")")
      ->check(CLI::Range(uint64_t{1}, uint64_t{1} << 40));
  cmd.add_flag("--strict", strict,
               "a model that draws nothing, or drops faces, is an error instead of a warning");
}

void print_load_stats(const LoadReport& s) {
  if (s.faces_bad_index || s.faces_too_few_corners || s.faces_too_many_corners ||
      s.points_lines_dropped)
    std::fprintf(stderr,
                 "dropped:   %zu faces with bad indices, %zu with fewer than 3 corners, %zu with "
                 "more than 255; %zu point or line elements\n",
                 s.faces_bad_index, s.faces_too_few_corners, s.faces_too_many_corners,
                 s.points_lines_dropped);
  std::fprintf(stderr,
               "graph:     %llu instances, %llu triangles to draw; %s of memory charged; loaded in "
               "%.2f ms\n",
               static_cast<unsigned long long>(s.instances),
               static_cast<unsigned long long>(s.instanced_triangles),
               format_byte_size(s.memory_bytes).c_str(), s.ms);
}

}  // namespace candela::app
