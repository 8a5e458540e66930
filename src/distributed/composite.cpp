// render_frame_data (candela/distributed.h): share the draws, rasterize the share with its
// z-buffer, binary-swap z-compositing, gather to rank 0. A pixel travels as (r, g, b, depth,
// rank); compositing keeps the least (depth, rank), an order-free rule, so the fold of the ranks
// past a power of two and the swap's pairing need no care for the order of submission.
#include <candela/distributed.h>
#include <candela/error.h>
#include <mpi.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <limits>

namespace candela::distributed {
namespace {

struct Sample {
  float r, g, b, depth;
  uint32_t rank;
};
static_assert(sizeof(Sample) == 20);

bool nearer(const Sample& a, const Sample& b) {
  return a.depth < b.depth || (a.depth == b.depth && a.rank < b.rank);
}

void composite(Sample* mine, const Sample* theirs, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (nearer(theirs[i], mine[i])) mine[i] = theirs[i];
}

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// The first draw of each rank's share: cuts where the running triangle count passes
// rank / size of the total.
std::vector<size_t> share_starts(const std::vector<size_t>& triangles, int size) {
  size_t total = 0;
  for (size_t t : triangles) total += t;
  std::vector<size_t> starts(size_t(size) + 1, triangles.size());
  starts[0] = 0;
  size_t sum = 0, draw = 0;
  for (int r = 1; r < size; ++r) {
    const double target = double(total) * r / size;
    while (draw < triangles.size() && double(sum) + double(triangles[draw]) / 2 <= target)
      sum += triangles[draw++];
    starts[size_t(r)] = draw;
  }
  return starts;
}

void send_recv(const Sample* out, size_t n_out, Sample* in, size_t n_in, int partner,
               size_t& bytes_sent) {
  // Counts as bytes fit an int for frames up to 100 M pixels.
  MPI_Sendrecv(out, int(n_out * sizeof(Sample)), MPI_BYTE, partner, 201, in,
               int(n_in * sizeof(Sample)), MPI_BYTE, partner, 201, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
  bytes_sent += n_out * sizeof(Sample);
}

}  // namespace

void check_data_options(const RenderOptions& options) {
  if (options.renderer != Renderer::Raster || options.raster.depth_func != DepthFunc::Less ||
      options.raster.hidden_surface != HiddenSurface::ZBuffer ||
      options.antialias != Antialias::None || !options.aovs.empty() ||
      options.raster.edges != Edges::None)
    throw Exception("", 0,
                    "data distribution composites the rasterizer's z-buffer pictures: renderer "
                    "raster, depth test less, no painter, anti-aliasing, edges or AOVs");
}

Frame render_frame_data(const Session& session, Scene&& scene, const RenderOptions& options,
                        DataStats* stats_out) {
  check_data_options(options);
  const int rank = session.rank(), size = session.size();
  DataStats stats;
  const std::array<int, 2> picture = render_size(scene, options);
  const int width = picture[0], height = picture[1];
  const std::vector<size_t> triangles = scene.draw_triangles();
  const std::vector<size_t> starts = share_starts(triangles, size);
  stats.first_draw = starts[size_t(rank)], stats.end_draw = starts[size_t(rank) + 1];
  for (size_t d = stats.first_draw; d < stats.end_draw; ++d) stats.triangles += triangles[d];
  {
    Scene share = scene.draws(stats.first_draw, stats.end_draw);
    scene = std::move(share);  // the whole scene goes here (unless the caller keeps a copy)
  }
  RenderOptions o = options;
  o.raster.keep_window_depth = true;
  auto t = std::chrono::steady_clock::now();
  Frame frame = render(scene, o);
  stats.ms_render = ms_since(t);
  scene = Scene();

  const size_t pixels = size_t(width) * size_t(height);
  std::vector<Sample> image(pixels);
  for (size_t i = 0; i < pixels; ++i)
    image[i] = {frame.color[3 * i], frame.color[3 * i + 1], frame.color[3 * i + 2],
                frame.window_depth[i], uint32_t(rank)};
  Frame result;
  result.width = width, result.height = height;
  result.renderer = frame.renderer, result.tone = frame.tone, result.stats = frame.stats;
  frame = Frame();

  t = std::chrono::steady_clock::now();
  int p = 1;
  while (p * 2 <= size) p *= 2;
  // Fold: rank p + i hands its picture to rank i.
  if (rank >= p) {
    MPI_Send(image.data(), int(pixels * sizeof(Sample)), MPI_BYTE, rank - p, 200, MPI_COMM_WORLD);
    stats.bytes_sent += pixels * sizeof(Sample);
  } else if (rank + p < size) {
    std::vector<Sample> other(pixels);
    MPI_Recv(other.data(), int(pixels * sizeof(Sample)), MPI_BYTE, rank + p, 200, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    composite(image.data(), other.data(), pixels);
  }
  // Binary swap among ranks 0 .. p-1: each round halves the span a rank owns, keeping the half
  // its side of the pair owns, and composites the partner's copy of it.
  size_t lo = 0, hi = pixels;
  if (rank < p) {
    std::vector<Sample> incoming;
    for (int bit = 1; bit < p; bit *= 2) {
      const int partner = rank ^ bit;
      const size_t mid = lo + (hi - lo) / 2;
      const bool keep_low = rank < partner;
      const size_t keep_lo = keep_low ? lo : mid, keep_hi = keep_low ? mid : hi;
      const size_t give_lo = keep_low ? mid : lo, give_hi = keep_low ? hi : mid;
      incoming.resize(keep_hi - keep_lo);
      send_recv(&image[give_lo], give_hi - give_lo, incoming.data(), keep_hi - keep_lo, partner,
                stats.bytes_sent);
      composite(&image[keep_lo], incoming.data(), keep_hi - keep_lo);
      lo = keep_lo, hi = keep_hi;
    }
  } else {
    lo = hi = 0;
  }
  // Gather every rank's span (the folded ranks own none) into rank 0's picture, in place.
  const int count = int((hi - lo) * sizeof(Sample)), offset = int(lo * sizeof(Sample));
  std::vector<int> counts(static_cast<size_t>(size)), offsets(static_cast<size_t>(size));
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Gather(&offset, 1, MPI_INT, offsets.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    MPI_Gatherv(MPI_IN_PLACE, count, MPI_BYTE, image.data(), counts.data(), offsets.data(),
                MPI_BYTE, 0, MPI_COMM_WORLD);
  } else {
    MPI_Gatherv(&image[lo], count, MPI_BYTE, nullptr, nullptr, nullptr, MPI_BYTE, 0,
                MPI_COMM_WORLD);
    stats.bytes_sent += size_t(count);
  }
  stats.ms_composite = ms_since(t);
  if (rank == 0) {
    result.color.resize(pixels * 3);
    for (size_t i = 0; i < pixels; ++i)
      result.color[3 * i] = image[i].r, result.color[3 * i + 1] = image[i].g,
                       result.color[3 * i + 2] = image[i].b;
  } else {
    result = Frame();
  }
  if (stats_out) *stats_out = stats;
  return result;
}

}  // namespace candela::distributed
