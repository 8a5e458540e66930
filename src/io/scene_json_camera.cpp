// The scene file's "image" and "camera" sections: JSON in, scene.image and scene.camera set.
// A camera is look-at (eye, target, up, fov_y or ortho_height, near, far) or OpenCV intrinsics
// and extrinsics (docs/cameras.md), whose image size becomes the scene's. The matrices are
// checked once the whole file is read (scene_file.cpp), when the image's aspect is known.
#include <cmath>

#include "core/fixed.h"
#include "io/scene_json.h"
#include "scene/camera.h"

namespace candela::io::scene_json {

using scene::MaterialId;
using scene::MeshId;
using scene::NodeId;

Status parse_image(Context& c, const Json& j) {
  const std::string path = "image";
  CANDELA_TRY(const Json* o, object_at(j, path));
  c.check_keys(*o, path, {"width", "height", "background"});
  const auto side = [](const Json& v, const std::string& p) {
    return integer_in(v, p, 1, kMaxImageSize);
  };
  scene::ImageSettings& im = c.scene.image;
  CANDELA_CHECK(read_key(*o, path, "width", im.width, side));
  CANDELA_CHECK(read_key(*o, path, "height", im.height, side));
  CANDELA_CHECK(read_key(*o, path, "background", im.background, color));
  return {};
}

// camera.opencv (docs/cameras.md): {"fx", "fy", "cx", "cy", "skew"?, "width", "height"} and
// either "world_to_camera" (4x4, row-major: 4 rows of 4 numbers) or "R" (3 rows of 3) and "t".
Result<std::vector<float>> numbers_at(const Json& v, const std::string& path, size_t rows,
                                      size_t cols) {
  std::vector<float> out;
  if (!v.is_array() || (rows > 1 && v.size() != rows))
    return fail(path, "expected " + std::to_string(rows) + " rows");
  for (size_t r = 0; r < rows; ++r) {
    const Json& row = rows == 1 ? v : v[r];
    if (rows == 1) {
      if (v.size() != cols) return fail(path, "expected " + std::to_string(cols) + " numbers");
    } else if (!row.is_array() || row.size() != cols) {
      return fail(path + "[" + std::to_string(r) + "]",
                  "expected " + std::to_string(cols) + " numbers");
    }
    for (size_t k = 0; k < cols; ++k) {
      const Json& x = rows == 1 ? v[k] : row[k];
      if (!x.is_number()) return fail(path, "expected numbers");
      out.push_back(x.get<float>());
    }
    if (rows == 1) break;
  }
  return out;
}

Status parse_opencv(Context& c, const Json& j, scene::Camera& cam) {
  const std::string path = "camera.opencv";
  CANDELA_TRY(const Json* o, object_at(j, path));
  c.check_keys(*o, path,
               {"fx", "fy", "cx", "cy", "skew", "width", "height", "world_to_camera", "R", "t"});
  scene::OpenCvCamera cv;
  for (const char* key : {"fx", "fy", "cx", "cy", "width", "height"})
    if (!member(*o, key)) return fail(join(path, key), "missing");
  CANDELA_CHECK(read_key(*o, path, "fx", cv.fx, number));
  CANDELA_CHECK(read_key(*o, path, "fy", cv.fy, number));
  CANDELA_CHECK(read_key(*o, path, "cx", cv.cx, number));
  CANDELA_CHECK(read_key(*o, path, "cy", cv.cy, number));
  CANDELA_CHECK(read_key(*o, path, "skew", cv.skew, number));
  float w = 0, h = 0;
  CANDELA_CHECK(read_key(*o, path, "width", w, number));
  CANDELA_CHECK(read_key(*o, path, "height", h, number));
  if (!(w >= 1 && w <= kMaxImageSize && h >= 1 && h <= kMaxImageSize && w == std::floor(w) &&
        h == std::floor(h)))
    return fail(
        path, "width and height must be whole numbers from 1 to " + std::to_string(kMaxImageSize));
  cv.width = static_cast<int>(w);
  cv.height = static_cast<int>(h);
  const Json* m = member(*o, "world_to_camera");
  const Json* r = member(*o, "R");
  const Json* t = member(*o, "t");
  if (m && (r || t))
    return fail(path, "give either \"world_to_camera\" or \"R\" and \"t\", not both");
  if (m) {
    CANDELA_TRY(const std::vector<float> e, numbers_at(*m, join(path, "world_to_camera"), 4, 4));
    for (int i = 0; i < 16; ++i) cv.camera_from_world.m[i / 4][i % 4] = e[size_t(i)];
  } else if (r && t) {
    CANDELA_TRY(const std::vector<float> rot, numbers_at(*r, join(path, "R"), 3, 3));
    CANDELA_TRY(const std::vector<float> tr, numbers_at(*t, join(path, "t"), 1, 3));
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) cv.camera_from_world.m[i][k] = rot[size_t(i * 3 + k)];
      cv.camera_from_world.m[i][3] = tr[size_t(i)];
    }
  } else if (r || t) {
    return fail(path, "\"R\" and \"t\" go together");
  }
  auto ok = scene::set_opencv(cam, cv);
  if (!ok) return fail(path, ok.error().message);
  // The intrinsics belong to their image size: render at it unless the file says otherwise.
  c.scene.image.width = cv.width;
  c.scene.image.height = cv.height;
  return {};
}

Status parse_camera(Context& c, const Json& j) {
  const std::string path = "camera";
  CANDELA_TRY(const Json* o, object_at(j, path));
  c.check_keys(*o, path,
               {"type", "eye", "target", "up", "fov_y", "ortho_height", "near", "far", "opencv"});
  scene::Camera& cam = c.scene.camera;
  if (const Json* t = member(*o, "type")) {
    CANDELA_TRY(const std::string type, string_value(*t, "camera.type"));
    if (type == "perspective")
      cam.projection = scene::Projection::Perspective;
    else if (type == "orthographic")
      cam.projection = scene::Projection::Orthographic;
    else
      return fail("camera.type",
                  "expected \"perspective\" or \"orthographic\", got \"" + type + "\"");
  }
  CANDELA_CHECK(read_key(*o, path, "eye", cam.eye, vec3));
  CANDELA_CHECK(read_key(*o, path, "target", cam.target, vec3));
  CANDELA_CHECK(read_key(*o, path, "up", cam.up, vec3));
  CANDELA_CHECK(read_key(*o, path, "fov_y", cam.fov_y_deg, number));
  CANDELA_CHECK(read_key(*o, path, "ortho_height", cam.ortho_height, number));
  CANDELA_CHECK(read_key(*o, path, "near", cam.near, number));
  CANDELA_CHECK(read_key(*o, path, "far", cam.far, number));
  if (const Json* cv = member(*o, "opencv")) CANDELA_CHECK(parse_opencv(c, *cv, cam));
  return {};
}

}  // namespace candela::io::scene_json
