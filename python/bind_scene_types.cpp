// Bindings of the scene's value types: texture slots, the Phong and metal-roughness models,
// materials, lights, cameras (look-at, orthographic, OpenCV) and what a loaded scene holds.
#include <pybind11/stl.h>

#include "module_util.h"

namespace candela::python {

void bind_scene_types(py::module_& m) {
  py::class_<TextureSlot>(m, "TextureSlot")
      .def(kwargs_init<TextureSlot>())
      .def_readwrite("texture", &TextureSlot::texture)
      .def_readwrite("wrap_u", &TextureSlot::wrap_u)
      .def_readwrite("wrap_v", &TextureSlot::wrap_v)
      .def_readwrite("filter", &TextureSlot::filter)
      .def_readwrite("offset", &TextureSlot::offset)
      .def_readwrite("rotation_rad", &TextureSlot::rotation_rad)
      .def_readwrite("scale", &TextureSlot::scale);
  py::class_<Phong>(m, "Phong")
      .def(kwargs_init<Phong>())
      .def_readwrite("ambient", &Phong::ambient)
      .def_readwrite("diffuse", &Phong::diffuse)
      .def_readwrite("specular", &Phong::specular)
      .def_readwrite("shininess", &Phong::shininess)
      .def_readwrite("specular_color", &Phong::specular_color)
      .def_readwrite("blinn", &Phong::blinn)
      .def_readwrite("reflectivity", &Phong::reflectivity)
      .def_readwrite("transparency", &Phong::transparency)
      .def_readwrite("ior", &Phong::ior)
      .def_readwrite("absorption", &Phong::absorption);
  py::class_<MetalRoughness>(m, "MetalRoughness")
      .def(kwargs_init<MetalRoughness>())
      .def_readwrite("metallic", &MetalRoughness::metallic)
      .def_readwrite("roughness", &MetalRoughness::roughness)
      .def_readwrite("metallic_roughness_texture", &MetalRoughness::metallic_roughness_texture)
      .def_readwrite("occlusion_texture", &MetalRoughness::occlusion_texture)
      .def_readwrite("occlusion_strength", &MetalRoughness::occlusion_strength)
      .def_readwrite("transmission", &MetalRoughness::transmission)
      .def_readwrite("ior", &MetalRoughness::ior);
  py::class_<Material>(m, "Material")
      .def(kwargs_init<Material>())
      .def_readwrite("name", &Material::name)
      .def_readwrite("base_color", &Material::base_color)
      .def_readwrite("base_color_texture", &Material::base_color_texture)
      .def_readwrite("opacity", &Material::opacity)
      .def_readwrite("alpha_mode", &Material::alpha_mode)
      .def_readwrite("alpha_cutoff", &Material::alpha_cutoff)
      .def_readwrite("emissive", &Material::emissive)
      .def_readwrite("emissive_texture", &Material::emissive_texture)
      .def_readwrite("normal_texture", &Material::normal_texture)
      .def_readwrite("shading", &Material::shading)
      .def_readwrite("two_sided", &Material::two_sided)
      .def_readwrite("model", &Material::model)
      .def_readwrite("scattering", &Material::scattering)
      .def_readwrite("checker_size", &Material::checker_size)
      .def_readwrite("checker_color", &Material::checker_color);

  py::class_<DirectionalLight>(m, "DirectionalLight")
      .def(kwargs_init<DirectionalLight>())
      .def_readwrite("direction", &DirectionalLight::direction)
      .def_readwrite("color", &DirectionalLight::color)
      .def_readwrite("intensity", &DirectionalLight::intensity);
  py::class_<PointLight>(m, "PointLight")
      .def(kwargs_init<PointLight>())
      .def_readwrite("position", &PointLight::position)
      .def_readwrite("color", &PointLight::color)
      .def_readwrite("intensity", &PointLight::intensity)
      .def_readwrite("attenuation", &PointLight::attenuation);
  py::class_<SpotLight>(m, "SpotLight")
      .def(kwargs_init<SpotLight>())
      .def_readwrite("position", &SpotLight::position)
      .def_readwrite("direction", &SpotLight::direction)
      .def_readwrite("color", &SpotLight::color)
      .def_readwrite("intensity", &SpotLight::intensity)
      .def_readwrite("attenuation", &SpotLight::attenuation)
      .def_readwrite("inner_angle_deg", &SpotLight::inner_angle_deg)
      .def_readwrite("outer_angle_deg", &SpotLight::outer_angle_deg);

  py::class_<Camera>(m, "Camera")
      .def(kwargs_init<Camera>())
      .def_readwrite("projection", &Camera::projection)
      .def_readwrite("eye", &Camera::eye)
      .def_readwrite("target", &Camera::target)
      .def_readwrite("up", &Camera::up)
      .def_readwrite("fov_y_deg", &Camera::fov_y_deg)
      .def_readwrite("left", &Camera::left)
      .def_readwrite("right", &Camera::right)
      .def_readwrite("bottom", &Camera::bottom)
      .def_readwrite("top", &Camera::top)
      .def_readwrite("width", &Camera::width)
      .def_readwrite("height", &Camera::height)
      .def_readwrite("near", &Camera::near)
      .def_readwrite("far", &Camera::far)
      .def_property(
          "K",
          [](const Camera& c) {
            return py::array_t<float>({3, 3}, c.K.data());
          },
          [](Camera& c, const py::object& o) { c.K = matrix3(o, "K"); })
      .def_property(
          "R",
          [](const Camera& c) {
            return py::array_t<float>({3, 3}, c.R.data());
          },
          [](Camera& c, const py::object& o) { c.R = matrix3(o, "R"); })
      .def_readwrite("t", &Camera::t)
      .def("validate", [](const Camera& c) { validate(c); });
  m.def("look_at", &Camera::look_at, py::arg("eye"), py::arg("target"),
        py::arg("up") = Float3{0, 1, 0}, py::arg("fov_y") = 45.0f, py::arg("near") = 0.1f,
        py::arg("far") = 100.0f);
  m.def("orthographic", &Camera::orthographic, py::arg("left"), py::arg("right"), py::arg("bottom"),
        py::arg("top"), py::arg("near"), py::arg("far"), py::arg("eye") = Float3{0, 0, 0},
        py::arg("target") = Float3{0, 0, -1}, py::arg("up") = Float3{0, 1, 0});
  m.def(
      "from_opencv",
      [](const py::object& K, const py::object& R, const py::object& t, int width, int height,
         float near, float far) {
        const FloatArray ta = FloatArray::ensure(t);
        if (!ta || ta.size() != 3) throw Exception("", 0, "t: expected 3 numbers");
        return Camera::from_opencv(matrix3(K, "K"), matrix3(R, "R"),
                                   {ta.data()[0], ta.data()[1], ta.data()[2]}, width, height, near,
                                   far);
      },
      py::arg("K"), py::arg("R"), py::arg("t"), py::arg("width"), py::arg("height"),
      py::arg("near") = 0.01f, py::arg("far") = 1000.0f);
  m.def(
      "opencv_parameters",
      [](const Camera& c, int width, int height) {
        const PinholeParameters p = opencv_parameters(c, width, height);
        return py::make_tuple(py::array_t<float>({3, 3}, p.K.data()),
                              py::array_t<float>({3, 3}, p.R.data()),
                              py::array_t<float>(py::ssize_t(3), p.t.data()));
      },
      py::arg("camera"), py::arg("width"), py::arg("height"));
  m.def("project", &project, py::arg("camera"), py::arg("point"), py::arg("width"),
        py::arg("height"));

  py::class_<ObjectInfo>(m, "ObjectInfo")
      .def_readonly("id", &ObjectInfo::id)
      .def_readonly("name", &ObjectInfo::name)
      .def_readonly("mesh", &ObjectInfo::mesh)
      .def_readonly("material", &ObjectInfo::material);
  py::class_<TextureInfo>(m, "TextureInfo")
      .def_readonly("name", &TextureInfo::name)
      .def_readonly("width", &TextureInfo::width)
      .def_readonly("height", &TextureInfo::height);
  py::class_<SceneInfo>(m, "SceneInfo")
      .def_readonly("meshes", &SceneInfo::meshes)
      .def_readonly("triangles", &SceneInfo::triangles)
      .def_readonly("vertices", &SceneInfo::vertices)
      .def_readonly("objects", &SceneInfo::objects)
      .def_readonly("materials", &SceneInfo::materials)
      .def_readonly("textures", &SceneInfo::textures)
      .def_readonly("directional_lights", &SceneInfo::directional_lights)
      .def_readonly("point_lights", &SceneInfo::point_lights)
      .def_readonly("spot_lights", &SceneInfo::spot_lights)
      .def_readonly("emissive_materials", &SceneInfo::emissive_materials)
      .def_readonly("environment", &SceneInfo::environment)
      .def_readonly("camera", &SceneInfo::camera)
      .def_readonly("width", &SceneInfo::width)
      .def_readonly("height", &SceneInfo::height)
      .def_readonly("bounds_min", &SceneInfo::bounds_min)
      .def_readonly("bounds_max", &SceneInfo::bounds_max)
      .def_readonly("bounds_empty", &SceneInfo::bounds_empty)
      .def_readonly("faces_dropped", &SceneInfo::faces_dropped)
      .def_readonly("warnings", &SceneInfo::warnings);
}

}  // namespace candela::python
