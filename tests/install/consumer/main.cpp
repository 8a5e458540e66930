// Renders a triangle through the installed candela and checks what came back: the picture is
// lit where the triangle is, the depth AOV is the triangle's distance (3), the background's +inf.
// Prints "rendered" and exits 0 when all holds.
#include <candela/candela.h>

#include <cmath>
#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
  try {
    candela::Scene scene;
    const std::vector<float> positions{-1, -1, 0, 1, -1, 0, 0, 1, 0};
    const std::vector<uint32_t> indices{0, 1, 2};
    candela::MeshArrays mesh;
    mesh.positions = positions;
    mesh.indices = indices;
    candela::Material white;
    white.shading = candela::Shading::Unlit;
    white.base_color = {1, 1, 1};
    scene.add_object(scene.add_mesh(mesh), scene.add_material(white));
    scene.set_camera(candela::Camera::look_at({0, 0, 3}, {0, 0, 0}));
    candela::RenderOptions options;
    options.width = options.height = 32;
    options.aovs = {candela::Aov::Depth};
    const candela::Frame frame = candela::render(scene, options);
    const size_t centre = 16 * 32 + 16, corner = 0;
    if (frame.color[3 * centre] != 1 || std::abs(frame.depth[centre] - 3) > 1e-5 ||
        !std::isinf(frame.depth[corner])) {
      std::fprintf(stderr, "consumer: unexpected frame (colour %g, depth %g, %g)\n",
                   frame.color[3 * centre], frame.depth[centre], frame.depth[corner]);
      return 1;
    }
    if (argc > 1) candela::write_color(frame, argv[1]);
    std::printf("rendered with candela %s\n", candela::version());
    return 0;
  } catch (const candela::Exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
