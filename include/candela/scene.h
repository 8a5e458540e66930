// A Scene: everything a render needs (meshes, objects that draw them with a material and a
// transform, materials, textures, lights, the camera, background and environment), loaded from
// a file or built in memory. A value type: copies are independent (and cheap until one of them
// changes, copy-on-write). Methods throw candela::Exception on bad input, naming the problem.
#pragma once
#include <candela/camera.h>
#include <candela/export.h>
#include <candela/light.h>
#include <candela/limits.h>
#include <candela/material.h>
#include <candela/mesh.h>
#include <candela/texture.h>
#include <candela/types.h>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace candela {

struct LoadOptions {
  // glTF: the camera by name or index ("": the first one a node uses; none in the file: a
  // camera framing the scene).
  std::string camera{};
  // Files a scene or model refers to (a JSON scene's meshes and maps, OBJ mtllib and map_Kd,
  // glTF buffers and images) may lie outside the referring file's folder.
  bool allow_outside_paths = false;
  // A model that draws nothing, or that drops faces, is an error instead of a warning.
  bool strict = false;
  LoadLimits limits{};
  // Called now and then during a load (the file, the stage, done of total units of it);
  // returning false cancels the load, which then throws "load cancelled".
  std::function<bool(const std::string& file, const std::string& stage, uint64_t done,
                     uint64_t total)>
      progress{};
};

// An additional clipping plane (glClipPlane, docs/clip-planes.md): points with
// a x + b y + c z + d >= 0 are kept, the rest cut away, in every renderer. World space, or the eye
// space of the scene's camera (x right, y up, looking down -z).
struct ClipPlane {
  std::array<float, 4> plane{0, 1, 0, 0};  // a, b, c, d; (a, b, c) non-zero, all finite
  bool eye_space = false;
};
constexpr int kMaxClipPlanes = 8;  // cutting any one object: the scene's and the object's

struct ObjectInfo {
  ObjectId id = 0;
  std::string name{};
  MeshId mesh = 0;
  MaterialId material = kDefaultMaterial;
};
struct TextureInfo {
  std::string name{};
  int width = 0, height = 0;
};
struct SceneInfo {
  size_t meshes = 0, triangles = 0, vertices = 0;
  std::vector<ObjectInfo> objects{};   // every drawn object (nodes with a mesh), in draw order
  std::vector<std::string> materials;  // names, index = MaterialId - 1
  std::vector<TextureInfo> textures{};
  size_t directional_lights = 0, point_lights = 0, spot_lights = 0;
  size_t emissive_materials = 0;  // area lights for path, photon and radiosity
  bool environment = false;       // uniform or map
  Camera camera{};
  int width = 0, height = 0;                        // the scene's image size
  Float3 bounds_min{0, 0, 0}, bounds_max{0, 0, 0};  // world bounds of every drawn mesh
  bool bounds_empty = true;
  size_t faces_dropped = 0;             // faces with bad indices dropped on load
  LoadReport load{};                    // what loading dropped, expanded and charged
  std::vector<std::string> warnings{};  // what loading noticed (missing MTL, unknown keys, ...)
};

class CANDELA_API Scene {
 public:
  // An empty scene: the default material (kDefaultMaterial), no lights, the default camera,
  // an 800 x 600 image.
  Scene();
  ~Scene();
  Scene(const Scene&);
  Scene& operator=(const Scene&);
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;

  // A scene file (.json, docs/scene-format.md), a glTF 2.0 model (.gltf, .glb) or an OBJ mesh
  // (.obj); models without a camera get one framing them (and a light if they have none).
  static Scene load(const std::string& path, const LoadOptions& options = {});
  // The built-in demo (what `candela render` draws without a scene file).
  static Scene demo();

  MeshId add_mesh(const MeshArrays& mesh);
  // Draws `mesh` with `material`, placed by world_from_object; returns its object id.
  ObjectId add_object(MeshId mesh, MaterialId material = kDefaultMaterial,
                      const Matrix4& world_from_object = kIdentity, const std::string& name = "");
  MaterialId add_material(const Material& material);
  void set_material(MaterialId id, const Material& material);  // replaces it (also loaded ones)
  void set_object_material(ObjectId object, MaterialId material);
  void set_object_transform(ObjectId object, const Matrix4& world_from_object);
  // Clip planes cutting every object, and planes cutting one object after the scene's (each
  // call replaces that list). Throws for a bad plane or more than kMaxClipPlanes on an object.
  void set_clip_planes(const std::vector<ClipPlane>& planes);
  void set_object_clip_planes(ObjectId object, const std::vector<ClipPlane>& planes);
  TextureId add_texture(const ImageData& image);
  void add_light(const Light& light);
  void clear_lights();

  void set_camera(const Camera& camera);  // validated
  Camera camera() const;
  void set_image_size(int width, int height);  // the default size of a render
  void set_background(Float3 linear_rgb);
  void set_ambient_light(Float3 linear_rgb);  // the Phong ambient term's light
  // Light from every direction that hits nothing, for path and photon tracing: uniform, or an
  // equirectangular map (float RGB, top row = the zenith, u = 0.5 looking down -z).
  void set_environment(Float3 radiance);
  void set_environment_map(const ImageData& image, float intensity = 1, float rotation_deg = 0);

  SceneInfo info() const;

  // Sort-last rendering (candela/distributed.h): the triangles of every draw (a mesh as a node
  // places it; a shared node once per path to it), in the order the renderers submit them; and
  // a scene that draws only draws [first, end) of that order, each with its own transform and
  // material, with the same lights, materials, textures, camera and settings. Meshes that no
  // kept draw uses are left out (their ids stay, empty), so the copy holds only its share.
  std::vector<size_t> draw_triangles() const;
  Scene draws(size_t first, size_t end) const;

  struct Impl;  // src/render
  const Impl& impl() const { return *impl_; }

 private:
  Impl& mutable_impl();
  std::shared_ptr<Impl> impl_;
};

// The cameras of a views file (docs/scene-format.md, "Views": {"views": [camera, ...]}, each as
// a scene file's "camera"). An orthographic camera given by its ortho_height gets the window of
// that height for images of the given aspect (width / height). The file is read within limits;
// warnings (misspelt keys) go to `warnings` when given.
CANDELA_API std::vector<Camera> load_views(const std::string& path, float aspect = 4.0f / 3.0f,
                                           const LoadLimits& limits = {},
                                           std::vector<std::string>* warnings = nullptr);

}  // namespace candela
