// Replays inputs through the fuzz targets' entry points without libFuzzer, so that the normal
// and the sanitizer builds compile every target and run the regression inputs of
// tests/fuzz/regressions/ (and anyone can replay a finding under a debugger):
//   fuzz_replay TARGET FILE|FOLDER...
// Each fuzz_<target>.cpp is compiled here with LLVMFuzzerTestOneInput renamed to
// fuzz_<target>_one_input (tests/fuzz/CMakeLists.txt). Exit status 0 when every input ran.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#define CANDELA_FUZZ_TARGET(name) extern "C" int fuzz_##name##_one_input(const uint8_t*, size_t);
#include "fuzz_targets.inc"
#undef CANDELA_FUZZ_TARGET

namespace {

struct Target {
  const char* name;
  int (*run)(const uint8_t*, size_t);
};
const Target kTargets[] = {
#define CANDELA_FUZZ_TARGET(name) {#name, &fuzz_##name##_one_input},
#include "fuzz_targets.inc"
#undef CANDELA_FUZZ_TARGET
};

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const Target* target = nullptr;
  for (const Target& t : kTargets)
    if (argc > 1 && std::strcmp(argv[1], t.name) == 0) target = &t;
  if (!target) {
    std::fprintf(stderr, "usage: fuzz_replay TARGET FILE|FOLDER...; targets:");
    for (const Target& t : kTargets) std::fprintf(stderr, " %s", t.name);
    std::fprintf(stderr, "\n");
    return 2;
  }
  std::vector<fs::path> inputs;
  for (int i = 2; i < argc; ++i) {
    std::error_code ec;
    if (fs::is_directory(argv[i], ec)) {
      for (const auto& e : fs::directory_iterator(argv[i]))
        if (e.is_regular_file()) inputs.push_back(e.path());
    } else {
      inputs.push_back(argv[i]);
    }
  }
  for (const fs::path& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
    target->run(bytes.data(), bytes.size());
  }
  std::printf("%s: %zu inputs replayed\n", target->name, inputs.size());
  return 0;
}
