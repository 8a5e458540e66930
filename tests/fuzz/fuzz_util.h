// What the fuzz targets share: the limits they load under (small enough that no input can make a
// run take more than a few hundred MiB or a few seconds, so that libFuzzer's own memory and time
// limits flag only real findings), and a private folder to write an input into when the loader
// under test reads files (the checked reader, the folder rule and the MTL and glTF file callbacks
// are part of what is fuzzed).
#pragma once
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/limits.h"
#include "io/scene_file.h"

namespace candela::fuzz {

inline Limits fuzz_limits() {
  Limits l;
  l.max_file_bytes = 16 * kMiB;
  l.max_memory_bytes = 256 * kMiB;
  l.max_instances = 1 << 12;
  l.max_triangles = 1 << 20;
  l.max_texture_size = 1024;
  return l;
}

inline io::LoadOptions fuzz_options() {
  io::LoadOptions o;
  o.limits = fuzz_limits();
  return o;
}

// A folder of this process's own (in memory when /dev/shm exists), made on first use.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec)
                                           ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
    const std::filesystem::path d = base / ("candela_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(d, ec);
    return d;
  }();
  return dir;
}

// Writes bytes to scratch_dir() / name and returns the path.
inline std::string put(const std::string& name, const uint8_t* data, size_t size) {
  const std::filesystem::path p = scratch_dir() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p.string();
}

}  // namespace candela::fuzz
