// `candela bench --only radiosity`: the default radiosity solve of examples/cornell_diffuse.json
// (RadiositySettings defaults: patch area 0.0005 m^2, 128-pixel hemicube, unshot 1%), one run
// per thread count (a solve takes seconds, so one run is steady enough): solve seconds split
// into form factors and shooting, patches, shots, hemicube faces drawn.
#include <cstdio>
#include <filesystem>

#include "bench.h"
#include "io/scene_file.h"
#include "light/radiosity.h"

namespace candela::bench {

int run_radiosity_bench(const std::string& examples_dir, const std::vector<int>& threads) {
  const std::string path =
      (std::filesystem::path(examples_dir) / "cornell_diffuse.json").lexically_normal().string();
  auto scene = io::load_scene_file(path);
  if (!scene) {
    std::fprintf(stderr, "bench: %s\n", scene.error().to_string().c_str());
    return 1;
  }
  std::printf("radiosity bench: %s, default settings, one run per thread count\n", path.c_str());
  std::printf("%-8s %8s %7s %8s %9s %15s %11s %8s\n", "threads", "patches", "shots", "faces",
              "solve s", "form factors s", "shooting s", "unshot");
  for (int t : threads) {
    light::RadiositySettings rs;
    rs.threads = t;
    light::RadiosityStats st;
    if (auto r = light::solve_radiosity(*scene, rs, &st); !r) {
      std::fprintf(stderr, "bench: %s\n", r.error().to_string().c_str());
      return 1;
    }
    std::printf("%-8d %8zu %7zu %8zu %9.3f %15.3f %11.3f %8.4f\n", t, st.patches, st.shots,
                st.hemicube_renders, st.ms_solve / 1e3, st.ms_form_factors / 1e3, st.ms_shoot / 1e3,
                st.unshot_fraction());
  }
  return 0;
}

}  // namespace candela::bench
