// `candela bench --only gi`: the global-illumination figures of the issue, on the Cornell box
// examples at 512x512:
//   path:    the path tracer's camera samples per second on examples/cornell.json (glass
//            sphere) and examples/cornell_diffuse.json, 4 spp per frame, at each thread count;
//   rms:     the time to reach a stated relative RMS error (20% and 10%) against a long
//            reference (1024 spp unless --gi-reference-spp says otherwise) on the diffuse box,
//            rendering progressively in passes of 4 spp as `--time` does, at the last thread
//            count. Relative RMS = sqrt(mean over pixels and channels of (x - ref)^2) / mean of
//            ref, up to a quarter of the reference's spp (past that its own noise dominates). The
//            reference is rendered once (minutes) and cached in the temp folder, keyed by its
//            spp; its own error (from its variance estimate) is printed when it is rendered;
//   photon:  1M global + 1M caustic photons shot and stored (kd-tree build included) on
//            cornell.json, then the gather at 512x512, 1 spp, 1 final-gather ray per sample.
#include "gi_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/timer.h"
#include "io/scene_file.h"
#include "light/render_gi.h"

namespace candela::bench {
namespace {

namespace fs = std::filesystem;
constexpr int kSize = 512;

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Raw little-endian floats after a one-line header; a cache, not a user format.
bool read_reference(const fs::path& p, int spp, std::vector<Color>& out) {
  std::ifstream in(p, std::ios::binary);
  std::string header;
  if (!in || !std::getline(in, header) ||
      header != "candela-gi-reference 512 " + std::to_string(spp))
    return false;
  out.resize(size_t(kSize) * kSize);
  in.read(reinterpret_cast<char*>(out.data()), std::streamsize(out.size() * sizeof(Color)));
  return bool(in);
}

void write_reference(const fs::path& p, int spp, const std::vector<Color>& px) {
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  std::ofstream out(p, std::ios::binary);
  out << "candela-gi-reference 512 " << spp << "\n";
  out.write(reinterpret_cast<const char*>(px.data()), std::streamsize(px.size() * sizeof(Color)));
}

double relative_rms(const light::GiAccumulator& acc, const std::vector<Color>& ref) {
  double se = 0, sum = 0;
  for (size_t i = 0; i < ref.size(); ++i) {
    const Color d = acc.mean(i) - ref[i];
    se += dot(d, d);
    sum += ref[i].x + ref[i].y + ref[i].z;
  }
  return sum > 0 ? std::sqrt(se / (3.0 * ref.size())) / (sum / (3.0 * ref.size())) : 0;
}

int bench_path(const GiBenchOptions& o, const scene::Scene& glass, const scene::Scene& diffuse) {
  for (const auto& [name, sc] :
       {std::pair{"cornell", &glass}, std::pair{"cornell_diffuse", &diffuse}})
    for (int threads : o.threads) {
      light::GiSettings g;
      g.threads = threads;
      g.spp = 4;
      std::vector<double> rates;
      for (int f = 0; f < o.warmup + o.frames; ++f) {
        g.seed = uint64_t(f);
        trace::TraceImage img;
        auto r = light::render_gi(*sc, g, kSize, kSize, img);
        if (!r) {
          std::fprintf(stderr, "candela: %s\n", r.error().to_string().c_str());
          return 1;
        }
        if (f >= o.warmup) rates.push_back(r->samples_per_s());
      }
      std::printf("path:   %-16s 512x512 4 spp, %d thread%s: %6.3f Msamples/s\n", name, threads,
                  threads == 1 ? " " : "s", median_of(rates) / 1e6);
    }
  return 0;
}

int bench_rms(const GiBenchOptions& o, const scene::Scene& diffuse) {
  const int threads = o.threads.back();
  light::GiSettings g;
  g.threads = threads;
  const fs::path cache = fs::temp_directory_path() / "candela-bench" /
                         ("cornell_diffuse_512_" + std::to_string(o.reference_spp) + "spp.ref");
  std::vector<Color> ref;
  double ref_error = 0;
  if (read_reference(cache, o.reference_spp, ref)) {
    std::printf("rms:    reference %d spp read from %s\n", o.reference_spp, cache.string().c_str());
  } else {
    std::printf("rms:    rendering the %d-spp reference (cached in %s)...\n", o.reference_spp,
                cache.string().c_str());
    std::fflush(stdout);
    g.spp = o.reference_spp;
    g.seed = 0x5eed;
    Progress progress([](double fraction, const std::string&) {
      std::fprintf(stderr, "\rgi: %3d%%%s", int(fraction * 100), fraction >= 1 ? "\n" : "");
      return true;
    });
    g.progress = &progress;
    trace::TraceImage img;
    light::GiAccumulator acc;
    Stopwatch sw;
    auto r = light::render_gi(diffuse, g, kSize, kSize, img, &acc);
    if (!r) {
      std::fprintf(stderr, "candela: %s\n", r.error().to_string().c_str());
      return 1;
    }
    ref = img.pixels;
    write_reference(cache, o.reference_spp, ref);
    std::printf("rms:    reference rendered in %.1f s\n", sw.seconds());
    ref_error = std::sqrt(r->mean_variance);
    g.progress = nullptr;
  }
  g.seed = 1;
  parallel::Executor ex(threads);
  auto frame = light::prepare_gi(diffuse, g, kSize, kSize, ex);
  if (!frame) {
    std::fprintf(stderr, "candela: %s\n", frame.error().to_string().c_str());
    return 1;
  }
  light::GiAccumulator acc;
  double seconds = 0, reached20 = 0, reached10 = 0;
  double rms = 1;
  // Past a quarter of the reference's samples its own noise dominates the measured error.
  const uint32_t max_spp = uint32_t(std::max(4, o.reference_spp / 4));
  while (rms > 0.10 && acc.samples < max_spp) {
    Stopwatch sw;
    light::render_gi_pass(**frame, g, 4, acc, ex);
    seconds += sw.seconds();
    rms = relative_rms(acc, ref);
    if (rms <= 0.20 && reached20 == 0) reached20 = seconds;
    if (rms <= 0.10 && reached10 == 0) reached10 = seconds;
    if ((acc.samples & (acc.samples - 1)) == 0)
      std::printf("rms:    %4u spp  %7.2f s  relative RMS %.4f\n", acc.samples, seconds, rms);
  }
  std::printf(
      "rms:    cornell_diffuse 512x512, passes of 4 spp, %d thread%s: 20%% RMS in %.2f s, 10%% RMS "
      "in %.2f s "
      "(%u spp)%s\n",
      threads, threads == 1 ? "" : "s", reached20, reached10, acc.samples,
      reached10 == 0 ? " [not reached]" : "");
  if (ref_error > 0)
    std::printf("rms:    the reference's own luminance standard error: %.4g\n", ref_error);
  return 0;
}

int bench_photon(const GiBenchOptions& o, const scene::Scene& glass) {
  for (int threads : o.threads) {
    light::GiSettings g;
    g.method = light::GiMethod::Photon;
    g.threads = threads;
    g.spp = 1;
    g.photon.global_photons = 1'000'000;
    g.photon.caustic_photons = 1'000'000;
    g.photon.gather_rays = 1;
    std::vector<double> shoot, gather;
    light::GiStats last;
    for (int f = 0; f < o.warmup + o.frames; ++f) {
      trace::TraceImage img;
      auto r = light::render_gi(glass, g, kSize, kSize, img);
      if (!r) {
        std::fprintf(stderr, "candela: %s\n", r.error().to_string().c_str());
        return 1;
      }
      if (f >= o.warmup) shoot.push_back(r->ms_photons), gather.push_back(r->ms_render);
      last = *r;
    }
    std::printf(
        "photon: cornell 1M+1M photons (%zu global, %zu caustic stored), %d thread%s: shoot %7.1f "
        "ms, "
        "gather 512x512 1 spp %7.1f ms\n",
        last.photons_global, last.photons_caustic, threads, threads == 1 ? " " : "s",
        median_of(shoot), median_of(gather));
  }
  return 0;
}

}  // namespace

int run_gi_bench(const GiBenchOptions& o) {
  auto glass = io::load_scene_file(o.examples_dir + "/cornell.json");
  auto diffuse = io::load_scene_file(o.examples_dir + "/cornell_diffuse.json");
  if (!glass || !diffuse) {
    std::printf(
        "gi:     skipped, %s/cornell.json or cornell_diffuse.json not readable (pass --examples "
        "DIR)\n",
        o.examples_dir.c_str());
    return 0;
  }
  int rc = 0;
  if (o.path) rc |= bench_path(o, *glass, *diffuse);
  if (o.rms) rc |= bench_rms(o, *diffuse);
  if (o.photon) rc |= bench_photon(o, *glass);
  return rc;
}

}  // namespace candela::bench
