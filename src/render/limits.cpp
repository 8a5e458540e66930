// candela/limits.h: the public limits are core/limits.h's (the same defaults, checked here at
// compile time) and the byte sizes of the options are core's parse_bytes / format_bytes.
#include "core/limits.h"

#include <candela/limits.h>

#include "render/limits_convert.h"

namespace candela {

static_assert(LoadLimits{}.max_file_bytes == Limits{}.max_file_bytes);
static_assert(LoadLimits{}.max_memory_bytes == Limits{}.max_memory_bytes);
static_assert(LoadLimits{}.max_instances == Limits{}.max_instances);
static_assert(LoadLimits{}.max_triangles == Limits{}.max_triangles);
static_assert(LoadLimits{}.max_texture_size == Limits{}.max_texture_size);
static_assert(LoadLimits::kInstancesCeiling == kMaxInstancesCeiling);

std::optional<uint64_t> parse_byte_size(const std::string& text) {
  return parse_bytes(text);
}

std::string format_byte_size(uint64_t bytes) {
  return format_bytes(bytes);
}

namespace api {

Limits to_internal(const LoadLimits& l) {
  Limits out;
  out.max_file_bytes = l.max_file_bytes;
  out.max_memory_bytes = l.max_memory_bytes;
  out.max_instances = l.max_instances;
  out.max_triangles = l.max_triangles;
  out.max_texture_size = l.max_texture_size;
  return out;
}

}  // namespace api
}  // namespace candela
