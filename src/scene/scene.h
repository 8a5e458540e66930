// The scene model shared by every renderer: meshes, materials, lights, the camera and the
// scene graph. A Scene owns all of its data in contiguous vectors; nodes refer to meshes and
// materials by index. It is built by io/ (scene files, OBJ) or by code, then only read.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/bounds.h"
#include "core/limits.h"
#include "core/mat4.h"
#include "core/vec.h"
#include "scene/texture.h"

namespace candela::scene {

using MeshId = uint32_t;
using MaterialId = uint32_t;
using NodeId = uint32_t;
constexpr uint32_t kNone = UINT32_MAX;

// The exact surface a built-in shape tessellates, in the mesh's object space, for the ray
// tracer (which intersects it directly); the rasterizer always draws the triangles.
// None: the triangles are the surface. Sphere: radius size.x at the origin. Plane: the
// rectangle |x| <= size.x/2, |z| <= size.z/2 in y = 0, facing +y. Box: edge lengths size.
// Disk: x^2 + z^2 <= size.x^2 in y = 0, facing +y (its mesh is a triangle fan inside it).
enum class AnalyticKind : uint8_t { None, Sphere, Plane, Box, Disk };
struct AnalyticShape {
  AnalyticKind kind = AnalyticKind::None;
  Vec3 size;
};

// An indexed triangle mesh, one array per attribute (structure of arrays). normals, colors and
// uvs are either empty or as long as positions.
struct Mesh {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Color> colors;
  std::vector<Vec2> uvs;
  std::vector<uint32_t> indices;  // three per triangle, counter-clockwise front faces
  AnalyticShape analytic;         // set for built-in spheres, planes and cubes

  size_t triangle_count() const { return indices.size() / 3; }
  size_t vertex_count() const { return positions.size(); }
};

// Bounds of the finite positions (non-finite ones are left to the pipeline to drop and count).
Bounds3 mesh_bounds(const Mesh& mesh);

enum class AlphaMode : uint8_t { Opaque, Mask, Blend };

// Shading frequency of the Phong model (issue: flat, Gouraud, Phong), or no lighting at all.
enum class ShadingMode : uint8_t { Flat, Gouraud, Phong, Unlit };

// How the global-illumination renderers (path, photon, radiosity; docs/global-illumination.md)
// scatter light at a surface. Auto derives the lobes from the Phong/Whitted fields: transparency
// -> dielectric, reflectivity -> mirror, ks -> normalized Phong gloss, the rest Lambertian.
enum class BsdfKind : uint8_t { Auto, Diffuse, Glossy, Mirror, Dielectric };

// The lecture notes' Phong reflection model with Whitted's recursive terms: the surface model of
// scene files and OBJ/MTL. With C the material's colour (times texture and vertex colour):
// I = ka*Ia*C + sum_lights (kd*max(0,N.L)*C + ks*max(0,R.V or N.H)^shininess*S) * light,
// plus reflectivity x the mirrored ray and transparency x the refracted one (Whitted).
struct PhongModel {
  Color specular_color{1, 1, 1};  // S
  float ka = 1.0f;                // ambient coefficient, times the scene's ambient light
  float kd = 1.0f;
  float ks = 0.0f;
  float shininess = 32.0f;
  bool blinn = true;  // Blinn-Phong half vector instead of the reflected ray
  float reflectivity = 0.0f;
  float transparency = 0.0f;
  float ior = 1.5f;
  Color absorption{0, 0, 0};  // Beer-Lambert coefficient per unit length inside the medium
  // Global illumination: the scattering model (Auto derives it from the fields above).
  BsdfKind bsdf = BsdfKind::Auto;
};

// glTF 2.0's metallic-roughness model as the file states it (pbrMetallicRoughness with the
// material's colour as baseColorFactor, occlusionTexture, KHR_materials_transmission and
// KHR_materials_ior). Loading keeps it as it is; how it is shaded is each renderer's business
// (shading/metal_roughness.h maps it onto Phong terms).
struct MetalRoughnessModel {
  float metallic = 1.0f, roughness = 1.0f;
  // Linear; B = metallic, G = roughness, times the factors above.
  TextureRef metallic_roughness_texture;
  // Linear, R channel: the ambient term times 1 + strength * (R - 1).
  TextureRef occlusion_texture;
  float occlusion_strength = 1.0f;
  float transmission = 0.0f;
  float ior = 1.5f;
};

// Toon (cel) shading, the lecture notes' non-photorealistic look (shading/toon.h): per light,
// the diffuse intensity N.L (times its attenuation) is quantised into `bands` levels, band k of
// bands - 1 lighting at k / (bands - 1); an optional flat specular band where N.H^shininess
// reaches specular_threshold, and a rim of constant colour where 1 - N.V reaches rim_threshold.
//   I = ka*Ia*C + sum_lights (kd*band(N.L)*C + ks*[N.H^n >= t_s]*S) * light + rim*[1-N.V >= t_r]*S
// The global-illumination renderers shade it as the Phong model of the same ka, kd, ks, n, S.
constexpr int kMaxToonBands = 16;
struct ToonModel {
  int bands = 3;  // 2 .. kMaxToonBands
  // Band k starts where N.L reaches thresholds[k - 1] (ascending, in (0, 1)); without
  // explicit_thresholds the bands are even: thresholds k / bands.
  std::array<float, kMaxToonBands - 1> thresholds{};
  bool explicit_thresholds = false;
  float ka = 1.0f, kd = 1.0f;
  Color specular_color{1, 1, 1};  // S, of the specular band and the rim
  float ks = 0.0f;                // specular band strength (0: none)
  float shininess = 32.0f;
  float specular_threshold = 0.5f;
  float rim = 0.0f;  // rim strength (0: none)
  float rim_threshold = 0.7f;
};

// The closed set of surface models.
using SurfaceModel = std::variant<PhongModel, MetalRoughnessModel, ToonModel>;

// What every surface model shares: colour and its texture, normal map, emission, transparency
// by alpha, shading frequency, sidedness, and the procedural checker.
struct Material {
  std::string name = "default";
  Color color{0.8f, 0.8f, 0.8f};  // diffuse reflectance / glTF base colour, linear
  ShadingMode shading = ShadingMode::Phong;
  bool two_sided = false;  // never culled; back faces lit with the flipped normal
  // A 3D checker in object space (cells of checker_size, 0: off) alternating color and
  // checker_color (shading/checker.h, used by every renderer).
  float checker_size = 0.0f;
  Color checker_color{0.1f, 0.1f, 0.1f};
  TextureRef color_texture;   // multiplies color; its alpha multiplies opacity
  TextureRef normal_texture;  // tangent-space normal map
  TextureRef emissive_texture;
  // Added after lighting; in global illumination it makes any surface an area light emitting
  // that radiance from its front side (both sides when two_sided).
  Color emissive{0, 0, 0};
  float opacity = 1.0f;  // alpha, times the texture's and the vertex colour's
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;  // Mask: fragments with alpha below are discarded
  SurfaceModel model;

  PhongModel* phong() { return std::get_if<PhongModel>(&model); }
  const PhongModel* phong() const { return std::get_if<PhongModel>(&model); }
  const MetalRoughnessModel* metal_roughness() const {
    return std::get_if<MetalRoughnessModel>(&model);
  }
  const ToonModel* toon() const { return std::get_if<ToonModel>(&model); }
};

// Light sources. Intensity is linear radiance-like units times colour. Point and spot lights fall
// off as 1 / (constant + linear*d + quadratic*d^2).
struct Attenuation {
  float constant = 1, linear = 0, quadratic = 0;
};
struct DirectionalLight {
  Vec3 direction{0, -1, 0};  // the direction the light travels, world space
  Color color{1, 1, 1};
  float intensity = 1;
};
struct PointLight {
  Vec3 position{0, 0, 0};
  Color color{1, 1, 1};
  float intensity = 1;
  Attenuation attenuation;
};
struct SpotLight {
  Vec3 position{0, 0, 0};
  Vec3 direction{0, -1, 0};
  Color color{1, 1, 1};
  float intensity = 1;
  Attenuation attenuation;
  float inner_angle_deg = 20;  // full intensity inside, smooth falloff to the outer angle
  float outer_angle_deg = 30;
};
using Light = std::variant<DirectionalLight, PointLight, SpotLight>;

enum class Projection : uint8_t { Perspective, Orthographic };

// A pinhole camera in OpenCV's conventions (docs/cameras.md): the camera looks down +z with
// +x right and +y down; a camera-space point (X, Y, Z) lands on pixel
// u = fx X/Z + skew Y/Z + cx, v = fy Y/Z + cy, where the centre of the top-left pixel is
// (0, 0) and v grows downwards. camera_from_world is the extrinsic [R | t] (x_cam = R x + t)
// as a 4x4 with last row (0, 0, 0, 1). width and height are the image size the intrinsics
// belong to; render at that size for OpenCV's pixels.
struct OpenCvCamera {
  float fx = 500, fy = 500, cx = 319.5f, cy = 239.5f, skew = 0;
  int width = 640, height = 480;
  Mat4 camera_from_world;
};

// An orthographic view volume's window in view space, as glOrtho's left, right, bottom, top
// (any position, so off-centre views work); replaces ortho_height and the aspect ratio.
struct OrthoWindow {
  float left = -1, right = 1, bottom = -1, top = 1;
};

struct Camera {
  Vec3 eye{0, 0, 5};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  Projection projection = Projection::Perspective;
  float fov_y_deg = 45;    // perspective: vertical field of view
  float ortho_height = 2;  // orthographic: height of the view volume in world units
  std::optional<OrthoWindow> ortho_window;  // orthographic: when set, the window itself
  float near = 0.1f;
  float far = 100.0f;
  // When set, replaces eye/target/up/fov in camera_matrices (eye, target, up and fov_y_deg are
  // kept in step by scene::set_opencv for code that reads them).
  std::optional<OpenCvCamera> opencv;
};

// A node of the scene graph: its own transform relative to its parent, an optional mesh drawn
// with a material, and children. world_from_node = parent's world_from_node * local.
struct Node {
  std::string name;
  Mat4 local;
  MeshId mesh = kNone;
  MaterialId material = kNone;  // kNone: the scene's default material (index 0)
  std::vector<NodeId> children;
};

struct ImageSettings {
  int width = 800;
  int height = 600;
  Color background{0.05f, 0.05f, 0.08f};
};

// An equirectangular (latitude-longitude) radiance map for the GI renderers. Texel (i, j) covers
// u in [i, i+1)/width, v in [j, j+1)/height; v = 0 is the zenith (+y), v = 1 the nadir, and
// u = 0.5 looks toward -z with u growing toward +x (docs/scene-format.md).
struct EnvironmentMap {
  std::string name;  // the file, for messages
  int width = 0, height = 0;
  std::vector<Color> texels;  // linear radiance, row-major, top row (+y, the zenith) first
  float intensity = 1;        // multiplies every texel
  float rotation_deg = 0;     // turns the map about +y (counter-clockwise seen from above)
};

// An additional clipping plane (OpenGL's glClipPlane): points with a x + b y + c z + d >= 0 are
// kept, the rest cut away, in every renderer (docs/clip-planes.md). Eye-space planes are fixed
// to the scene's camera (its view_from_world), world-space ones to the world.
enum class ClipSpace : uint8_t { World, Eye };
struct ClipPlane {
  Vec4 plane;  // (a, b, c, d); (a, b, c) non-zero and everything finite (clip_planes.h)
  ClipSpace space = ClipSpace::World;
};
// A plane that cuts only one node's own mesh (not its children's), after the scene's planes.
struct NodeClipPlane {
  NodeId node = 0;
  ClipPlane plane;
};
// The clipper's slots: a mesh is cut by at most this many planes (the scene's and its node's).
constexpr int kMaxClipPlanes = 8;

struct Scene {
  ImageSettings image;
  Camera camera;
  Color ambient_light{0.1f, 0.1f, 0.1f};
  std::vector<Light> lights;
  std::vector<Material> materials;  // never empty once built: index 0 is the default
  std::vector<Texture> textures;
  std::vector<Mesh> meshes;
  std::vector<Node> nodes;
  std::vector<NodeId> roots;
  // Global illumination: the radiance arriving from every direction that hits nothing (a
  // uniform environment); unset, such rays bring black. The Phong renderers ignore it.
  std::optional<Color> environment;
  // An equirectangular radiance map; when set it replaces `environment`.
  std::optional<EnvironmentMap> environment_map;
  std::vector<ClipPlane> clip_planes;           // cut every mesh
  std::vector<NodeClipPlane> node_clip_planes;  // cut one node's mesh each
};

// One mesh drawn once: the result of flattening the graph.
struct Instance {
  NodeId node;
  MeshId mesh;
  MaterialId material;
  Mat4 world_from_object;
};

// Walks the graph with an explicit stack (push, multiply, pop; no recursion depth limit) and
// returns every node that has a mesh, in depth-first order. A child shared by several parents
// is drawn once per path (instancing). An edge back to a node on the current path (a cycle) or
// to a missing node is cut and counted. At most kMaxInstances instances are produced: the walk
// stops there, and subtrees that hold no mesh are not walked, so a graph whose expansion
// explodes (a node referenced twice on each of 60 levels) costs no more than the cap.
constexpr size_t kMaxInstances = kMaxInstancesCeiling;  // core/limits.h
struct FlattenResult {
  std::vector<Instance> instances;
  size_t edges_cut = 0;          // cycles and references to nodes that do not exist
  size_t instances_dropped = 0;  // past kMaxInstances
};
FlattenResult flatten(const Scene& scene);

// What flatten would produce, counted without expanding the graph: one pass over nodes and
// edges (each node's count is the sum over its children, shared children counted once per
// edge), saturating at UINT64_MAX. Exact for a graph without cycles; with cycles, edges back to
// a node being counted are cut as flatten cuts them, which may count some paths differently
// from flatten (whose cap then applies).
struct GraphCounts {
  uint64_t instances = 0;
  uint64_t triangles = 0;  // the sum over instances of their mesh's triangles
  bool cyclic = false;
};
GraphCounts count_instances(const Scene& scene);

}  // namespace candela::scene
