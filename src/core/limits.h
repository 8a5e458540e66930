// Resource limits, in one place: how large a file, an image, a texture, a scene graph or the
// memory of one load may be before candela refuses the input instead of running out of memory
// or time. The defaults and the reasoning behind each are in docs/limits.md; the CLI raises them
// with --max-memory, --max-instances and --max-triangles, the library through Limits.
// Budget keeps one load's running total of the memory its inputs declare, so that every declared
// size or count is checked before it is allocated, and the error names the file, the field and
// the number.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "core/fixed.h"
#include "core/result.h"

namespace candela {

constexpr uint64_t kKiB = uint64_t{1} << 10;
constexpr uint64_t kMiB = uint64_t{1} << 20;
constexpr uint64_t kGiB = uint64_t{1} << 30;

// Output images: kMaxImageSize a side (core/fixed.h: the rasterizer's fixed-point window range).
// Environment maps: 16k x 8k, the largest lat-long maps in common use (1.5 GiB of float RGB).
constexpr int kMaxEnvironmentWidth = 16384;
constexpr int kMaxEnvironmentHeight = 8192;
// Built-in shapes: at most this many segments along either parameter (4M vertices at most).
constexpr int kMaxShapeSegments = 2048;
// The largest instance count any limit may be raised to: scene::flatten stops there (4M
// instance records of 80 bytes, 320 MiB).
constexpr uint64_t kMaxInstancesCeiling = uint64_t{1} << 22;

struct Limits {
  // Any one file that is read: scene, mesh, buffer, texture, map, views, solution, SVG.
  uint64_t max_file_bytes = 2 * kGiB;
  // Estimated memory one load may fill with decoded data (file contents, parsed documents,
  // meshes, textures with their mip chains, maps, paths), charged before it is allocated.
  uint64_t max_memory_bytes = 4 * kGiB;
  // Instances once the scene graph is expanded (one per path from a root to a mesh).
  uint64_t max_instances = uint64_t{1} << 20;
  // Triangles drawn: the sum over the instances of their mesh's triangles.
  uint64_t max_triangles = uint64_t{1} << 28;
  // Texture images, pixels a side.
  int max_texture_size = 8192;
};

// One load's memory: charge() adds the bytes an input declares it needs and refuses them, before
// anything is allocated, when the total would pass limits.max_memory_bytes.
class Budget {
 public:
  Budget() = default;
  explicit Budget(const Limits& limits) : limits_(limits) {}

  const Limits& limits() const { return limits_; }
  uint64_t used() const { return used_; }
  // `file` and `what` name the input in the error ("meshes[0] POSITION: 4294967295 elements").
  Status charge(uint64_t bytes, const std::string& file, const std::string& what);

 private:
  Limits limits_;
  uint64_t used_ = 0;
};

// a * b, or UINT64_MAX when it overflows (sizes computed from untrusted counts).
constexpr uint64_t saturating_mul(uint64_t a, uint64_t b) {
  return a != 0 && b > UINT64_MAX / a ? UINT64_MAX : a * b;
}
constexpr uint64_t saturating_add(uint64_t a, uint64_t b) {
  return b > UINT64_MAX - a ? UINT64_MAX : a + b;
}

// "1.5 GiB", "512 MiB", "37 bytes".
std::string format_bytes(uint64_t bytes);
// "4G", "512M", "64k", "1.5GiB", "1000000" (bytes) -> bytes; nullopt when unreadable or zero.
std::optional<uint64_t> parse_bytes(const std::string& text);

}  // namespace candela
