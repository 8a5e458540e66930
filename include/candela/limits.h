// What one load may cost before candela refuses the input instead of running out of memory or
// time: file size, memory, instances, triangles, texture size (docs/limits.md gives each default
// and its reason; src/render checks that these defaults are the library's own). And what a load
// did: faces dropped by reason, the scene graph expanded, the memory charged.
#pragma once
#include <candela/export.h>

#include <cstdint>
#include <optional>
#include <string>

namespace candela {

struct LoadLimits {
  // Any one file that is read: scene, mesh, buffer, texture, map, views, solution, SVG.
  uint64_t max_file_bytes = uint64_t{2} << 30;
  // Decoded data one load may hold (documents, meshes, textures, maps, paths, an SVG canvas),
  // charged before it is allocated.
  uint64_t max_memory_bytes = uint64_t{4} << 30;
  // Instances once the scene graph is expanded (one per path from a root to a mesh), at most
  // kInstancesCeiling.
  uint64_t max_instances = uint64_t{1} << 20;
  // Triangles drawn: the sum over the instances of their mesh's triangles.
  uint64_t max_triangles = uint64_t{1} << 28;
  int max_texture_size = 8192;  // pixels a side
  static constexpr uint64_t kInstancesCeiling = uint64_t{1} << 22;
};

struct LoadReport {
  // Faces dropped by reason, and point or line elements (not drawn).
  size_t faces_bad_index = 0, faces_too_few_corners = 0, faces_too_many_corners = 0;
  size_t points_lines_dropped = 0;
  uint64_t instances = 0, instanced_triangles = 0;  // the scene graph, expanded
  uint64_t memory_bytes = 0;                        // charged to the memory budget
  double ms = 0;                                    // how long the load took
};

// "4G", "512M", "64k", "1.5GiB", "1000000" (bytes) -> bytes; nullopt when unreadable or zero.
CANDELA_API std::optional<uint64_t> parse_byte_size(const std::string& text);
// "1.5 GiB", "512 MiB", "37 bytes".
CANDELA_API std::string format_byte_size(uint64_t bytes);

}  // namespace candela
