// render_tiles (candela/render.h): the picture a rectangle at a time equals render()'s pixel for
// pixel, for every renderer, whatever order and shape the rectangles come in; bad rectangles
// and what tiles cannot carry (AOVs, a time budget) are refused. Scene::draws and the kept
// z-buffer compose the whole picture from shares of the draws.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>

#include "api_scenes.h"

namespace candela {
namespace {

// Rectangles of side `side` in reverse row order (not the frame loop's order), the last row and
// column partial; render_tiles' pieces pasted into a whole-frame colour array.
std::vector<float> tiled_colour(const Scene& scene, const RenderOptions& o, int side,
                                size_t* tiles = nullptr) {
  const std::array<int, 2> size = render_size(scene, o);
  const int w = size[0], h = size[1];
  std::vector<PixelRect> rects;
  for (int y = 0; y < h; y += side)
    for (int x = 0; x < w; x += side)
      rects.push_back({x, y, std::min(side, w - x), std::min(side, h - y)});
  std::reverse(rects.begin(), rects.end());
  size_t next = 0;
  std::vector<float> colour(size_t(w) * size_t(h) * 3, -1.0f);
  render_tiles(
      scene, o,
      [&]() -> std::optional<PixelRect> {
        if (next == rects.size()) return std::nullopt;
        return rects[next++];
      },
      [&](const PixelRect& r, Frame& tile) {
        EXPECT_EQ(tile.width, r.width);
        EXPECT_EQ(tile.height, r.height);
        for (int row = 0; row < r.height; ++row)
          std::copy_n(&tile.color[size_t(row) * size_t(r.width) * 3], size_t(r.width) * 3,
                      &colour[(size_t(r.y + row) * size_t(w) + size_t(r.x)) * 3]);
      });
  if (tiles) *tiles = next;
  return colour;
}

TEST(RenderTiles, EveryRendererGivesTheWholePicturesPixelsBitForBit) {
  const Scene scene = Scene::load(std::string(CANDELA_EXAMPLES) + "/cornell.json");
  for (Renderer r : {Renderer::Raster, Renderer::Whitted, Renderer::Path, Renderer::Photon,
                     Renderer::Radiosity}) {
    RenderOptions o;
    o.renderer = r;
    o.width = 37, o.height = 29;
    o.spp = r == Renderer::Raster || r == Renderer::Radiosity ? 0 : 2;
    o.seed = 5;
    o.photon.global_photons = o.photon.caustic_photons = 2000;
    o.radiosity.max_patch_area = 0.05f, o.radiosity.hemicube_res = 32;
    const Frame whole = render(scene, o);
    size_t tiles = 0;
    const std::vector<float> tiled = tiled_colour(scene, o, 10, &tiles);
    EXPECT_EQ(tiles, 4u * 3u) << renderer_name(r);
    EXPECT_EQ(tiled, whole.color) << renderer_name(r);
  }
}

TEST(RenderTiles, OneRectangleOfTheWholeFrameAndOnePixelTilesAgree) {
  const Scene scene = test::boxes_scene();
  RenderOptions o;
  o.renderer = Renderer::Path;
  o.width = 12, o.height = 9;
  o.spp = 3;
  const Frame whole = render(scene, o);
  EXPECT_EQ(tiled_colour(scene, o, 64), whole.color);
  EXPECT_EQ(tiled_colour(scene, o, 1), whole.color);
}

TEST(RenderTiles, RefusesRectanglesOutsideThePictureAndWhatTilesCannotCarry) {
  const Scene scene = test::square_scene();
  for (Renderer r : {Renderer::Raster, Renderer::Whitted, Renderer::Path}) {
    RenderOptions o;
    o.renderer = r;
    o.width = 16, o.height = 8;
    for (const PixelRect bad : {PixelRect{-1, 0, 4, 4}, PixelRect{0, 0, 0, 4},
                                PixelRect{14, 0, 4, 4}, PixelRect{0, 6, 4, 4}}) {
      bool asked = false;
      try {
        render_tiles(
            scene, o,
            [&]() -> std::optional<PixelRect> {
              if (asked) return std::nullopt;
              asked = true;
              return bad;
            },
            [](const PixelRect&, Frame&) { FAIL() << "a bad rectangle was rendered"; });
        FAIL() << "no exception";
      } catch (const Exception& e) {
        EXPECT_NE(std::string(e.what()).find("outside the 16x8 picture"), std::string::npos)
            << e.what();
      }
    }
  }
  RenderOptions o;
  o.aovs = {Aov::Depth};
  const auto none = []() -> std::optional<PixelRect> { return std::nullopt; };
  const auto sink = [](const PixelRect&, Frame&) {};
  EXPECT_THROW(render_tiles(scene, o, none, sink), Exception);
  o.aovs.clear();
  o.renderer = Renderer::Path;
  o.time_budget_s = 1;
  EXPECT_THROW(render_tiles(scene, o, none, sink), Exception);
}

// Sort-last compositing's pieces: the draws in submission order, a scene of some of them, the
// z-buffer kept. Two shares z-composited by least (window depth, share) are the whole picture.
TEST(SceneDraws, SharesCompositedByDepthThenShareOrderAreTheWholePicture) {
  const Scene scene = test::boxes_scene();
  EXPECT_EQ(scene.draw_triangles(), (std::vector<size_t>{2, 2, 2}));
  RenderOptions o;
  o.raster.keep_window_depth = true;
  const Frame whole = render(scene, o);
  const size_t n = size_t(whole.width) * size_t(whole.height);
  ASSERT_EQ(whole.window_depth.size(), n);
  size_t covered = 0;
  for (float z : whole.window_depth) {
    EXPECT_TRUE(z >= 0 && z <= 1);
    covered += z < 1;
  }
  EXPECT_GT(covered, n / 4);
  EXPECT_LT(covered, n);  // the sky is the background, depth 1
  for (size_t cut = 0; cut <= 3; ++cut) {
    const Frame a = render(scene.draws(0, cut), o), b = render(scene.draws(cut, 3), o);
    std::vector<float> colour(n * 3);
    for (size_t i = 0; i < n; ++i) {
      const Frame& f = b.window_depth[i] < a.window_depth[i] ? b : a;  // ties: the first share
      std::copy_n(&f.color[3 * i], 3, &colour[3 * i]);
    }
    EXPECT_EQ(colour, whole.color) << "cut at draw " << cut;
  }
  EXPECT_TRUE(render(scene.draws(1, 1), RenderOptions{}).color.size() == n * 3);
  EXPECT_THROW(scene.draws(2, 1), Exception);
  EXPECT_THROW(scene.draws(0, 4), Exception);
  RenderOptions path;
  path.renderer = Renderer::Path;
  path.raster.keep_window_depth = true;
  EXPECT_EQ(unused_options(path), std::vector<std::string>{"raster.keep_window_depth"});
}

}  // namespace
}  // namespace candela
