// The Python module candela._candela: the public C++ API (include/candela) bound with pybind11,
// and nothing else. python/candela/__init__.py builds the friendly API on it (keyword
// arguments, numpy conversions, tqdm progress, the Frame dict).
// Frames come back without copying: each numpy array views the Frame's own buffer and keeps the
// Frame alive (a capsule owning it is every array's base). Rendering releases the GIL; the
// progress callback takes it back for each call, and a Python exception raised there (or Ctrl-C)
// cancels the render and is raised again once it has stopped.
#include <candela/candela.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

namespace py = pybind11;
using namespace candela;

namespace {

// Keeps a Frame alive for the arrays that view it.
struct FrameHandle {
  std::shared_ptr<Frame> frame;
};

template <class T>
py::array view(const std::shared_ptr<Frame>& f, std::vector<T>& v, int channels) {
  std::vector<py::ssize_t> shape{f->height, f->width};
  if (channels > 1) shape.push_back(channels);
  auto* owner = new std::shared_ptr<Frame>(f);
  py::capsule base(owner, [](void* p) { delete static_cast<std::shared_ptr<Frame>*>(p); });
  return py::array_t<T>(shape, v.data(), base);
}

py::dict arrays_of(const std::shared_ptr<Frame>& f) {
  py::dict d;
  d["color"] = view(f, f->color, 3);
  for (int a = 0; a < kAovCount; ++a) {
    const Aov aov = static_cast<Aov>(a);
    if (!f->has(aov)) continue;
    if (aov_is_integer(aov))
      d[aov_name(aov)] =
          view(f, *const_cast<std::vector<uint32_t>*>(f->integers(aov)), aov_channels(aov));
    else
      d[aov_name(aov)] =
          view(f, *const_cast<std::vector<float>*>(f->floats(aov)), aov_channels(aov));
  }
  return d;
}

py::array_t<uint8_t> srgb8_array(std::vector<uint8_t> bytes, int width, int height) {
  auto* owner = new std::vector<uint8_t>(std::move(bytes));
  py::capsule base(owner, [](void* p) { delete static_cast<std::vector<uint8_t>*>(p); });
  return py::array_t<uint8_t>({py::ssize_t(height), py::ssize_t(width), py::ssize_t(3)},
                              owner->data(), base);
}

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<uint32_t, py::array::c_style | py::array::forcecast>;

void expect_shape(const py::array& a, std::initializer_list<py::ssize_t> tail, const char* what) {
  const auto* t = tail.begin();
  bool ok = a.ndim() == py::ssize_t(tail.size());
  for (py::ssize_t i = 1; ok && i < a.ndim(); ++i) ok = a.shape(i) == t[i];
  if (!ok) {
    std::string s = "(N";
    for (size_t i = 1; i < tail.size(); ++i) s += ", " + std::to_string(t[i]);
    throw Exception("", 0, std::string(what) + ": expected an array of shape " + s + ")");
  }
}

Matrix3 matrix3(const py::object& o, const char* what) {
  const FloatArray a = FloatArray::ensure(o);
  if (!a || a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3)
    throw Exception("", 0, std::string(what) + ": expected a 3x3 array");
  Matrix3 m;
  for (size_t i = 0; i < 9; ++i) m[i] = a.data()[i];
  return m;
}

Matrix4 matrix4(const py::object& o, const char* what) {
  const FloatArray a = FloatArray::ensure(o);
  if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw Exception("", 0, std::string(what) + ": expected a 4x4 array");
  Matrix4 m;
  for (size_t i = 0; i < 16; ++i) m[i] = a.data()[i];
  return m;
}

ImageData image_of(const py::array& pixels, bool srgb, const std::string& name, py::object& keep) {
  if (pixels.ndim() != 2 && pixels.ndim() != 3)
    throw Exception("", 0, "texture: expected an (H, W) or (H, W, C) array");
  ImageData im;
  im.height = int(pixels.shape(0)), im.width = int(pixels.shape(1));
  im.channels = pixels.ndim() == 3 ? int(pixels.shape(2)) : 1;
  im.srgb = srgb;
  im.name = name;
  if (py::isinstance<py::array_t<uint8_t>>(pixels)) {
    auto a = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(pixels);
    keep = a;
    im.u8 = {a.data(), size_t(a.size())};
  } else {
    FloatArray a = FloatArray::ensure(pixels);
    keep = a;
    im.f32 = {a.data(), size_t(a.size())};
  }
  return im;
}

// T built from keyword arguments naming its fields (Material(base_color=(1, 0, 0), ...)); an
// enum field also takes its name as a string (shading="flat").
template <class T>
T from_kwargs(const py::kwargs& kwargs) {
  py::object o = py::cast(T{});
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    if (!py::hasattr(o, key.c_str()))
      throw py::type_error(std::string(py::str(o.get_type().attr("__name__"))) +
                           "() got an unexpected keyword argument '" + key + "'");
    py::object value = py::reinterpret_borrow<py::object>(item.second);
    const py::object current = o.attr(key.c_str());
    if (py::isinstance<py::str>(value) && py::hasattr(current.get_type(), "__members__")) {
      const py::dict members = current.get_type().attr("__members__");
      if (!members.contains(value)) {
        std::string names;
        for (const auto& m : members)
          names += (names.empty() ? "" : ", ") + py::str(m.first).cast<std::string>();
        throw Exception(
            "", 0,
            key + ": expected one of " + names + ", got \"" + value.cast<std::string>() + "\"");
      }
      value = members[value];
    }
    o.attr(key.c_str()) = value;
  }
  return o.cast<T>();
}

template <class T>
auto kwargs_init() {
  return py::init([](const py::kwargs& kw) { return from_kwargs<T>(kw); });
}

// A Python progress callable around the render; remembers an exception it raised.
struct PythonProgress {
  py::object callable;
  std::optional<py::error_already_set> error;
  bool operator()(double fraction, const std::string& stage) {
    py::gil_scoped_acquire gil;
    if (error) return false;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (callable.is_none()) return true;
      const py::object r = callable(fraction, stage);
      return r.is_none() || r.cast<bool>();
    } catch (py::error_already_set& e) {
      error = std::move(e);
      return false;
    }
  }
};

FrameHandle render_scene(const Scene& scene, RenderOptions options, const py::object& progress) {
  auto state = std::make_shared<PythonProgress>();
  state->callable = progress;
  options.progress = [state](double f, const std::string& s) { return (*state)(f, s); };
  std::shared_ptr<Frame> frame;
  {
    py::gil_scoped_release release;
    try {
      frame = std::make_shared<Frame>(render(scene, options));
    } catch (const Cancelled&) {
      py::gil_scoped_acquire gil;
      if (!state->error) throw;
    }
  }
  if (state->error) throw std::move(*state->error);
  return {frame};
}

}  // namespace

PYBIND11_MODULE(_candela, m) {
  m.doc() = "candela, a CPU renderer (the C++ API bound as is; import candela for the Python API)";
  m.attr("__version__") = version();

  static py::exception<Exception> error(m, "Error", PyExc_RuntimeError);
  static py::exception<Cancelled> cancelled(m, "Cancelled", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Cancelled& e) {
      py::object inst = py::reinterpret_borrow<py::object>(cancelled.ptr())(e.what());
      inst.attr("file") = e.file(), inst.attr("line") = e.line(),
      inst.attr("message") = e.message();
      PyErr_SetObject(cancelled.ptr(), inst.ptr());
    } catch (const Exception& e) {
      py::object inst = py::reinterpret_borrow<py::object>(error.ptr())(e.what());
      inst.attr("file") = e.file(), inst.attr("line") = e.line(),
      inst.attr("message") = e.message();
      PyErr_SetObject(error.ptr(), inst.ptr());
    }
  });

  py::enum_<Renderer>(m, "Renderer")
      .value("raster", Renderer::Raster)
      .value("whitted", Renderer::Whitted)
      .value("path", Renderer::Path)
      .value("photon", Renderer::Photon)
      .value("radiosity", Renderer::Radiosity);
  py::enum_<Aov>(m, "Aov")
      .value("depth", Aov::Depth)
      .value("distance", Aov::Distance)
      .value("normal", Aov::Normal)
      .value("normal_view", Aov::NormalView)
      .value("object_id", Aov::ObjectId)
      .value("triangle_id", Aov::TriangleId)
      .value("material_id", Aov::MaterialId)
      .value("mask", Aov::Mask)
      .value("albedo", Aov::Albedo)
      .value("uv", Aov::Uv)
      .value("overdraw", Aov::Overdraw);
  py::enum_<Shading>(m, "Shading")
      .value("flat", Shading::Flat)
      .value("gouraud", Shading::Gouraud)
      .value("phong", Shading::Phong)
      .value("unlit", Shading::Unlit);
  py::enum_<AlphaMode>(m, "AlphaMode")
      .value("opaque", AlphaMode::Opaque)
      .value("mask", AlphaMode::Mask)
      .value("blend", AlphaMode::Blend);
  py::enum_<Scattering>(m, "Scattering")
      .value("auto", Scattering::Auto)
      .value("diffuse", Scattering::Diffuse)
      .value("glossy", Scattering::Glossy)
      .value("mirror", Scattering::Mirror)
      .value("dielectric", Scattering::Dielectric);
  py::enum_<Wrap>(m, "Wrap")
      .value("repeat", Wrap::Repeat)
      .value("mirrored_repeat", Wrap::MirroredRepeat)
      .value("clamp", Wrap::Clamp);
  py::enum_<TextureFilter>(m, "TextureFilter")
      .value("nearest", TextureFilter::Nearest)
      .value("bilinear", TextureFilter::Bilinear)
      .value("trilinear", TextureFilter::Trilinear);
  py::enum_<Projection>(m, "Projection")
      .value("perspective", Projection::Perspective)
      .value("orthographic", Projection::Orthographic)
      .value("opencv", Projection::OpenCv);
  py::enum_<Antialias>(m, "Antialias")
      .value("none", Antialias::None)
      .value("msaa2", Antialias::Msaa2)
      .value("msaa4", Antialias::Msaa4)
      .value("msaa8", Antialias::Msaa8)
      .value("ssaa2", Antialias::Ssaa2)
      .value("ssaa3", Antialias::Ssaa3)
      .value("ssaa4", Antialias::Ssaa4);
  py::enum_<Cull>(m, "Cull")
      .value("back", Cull::Back)
      .value("front", Cull::Front)
      .value("none", Cull::None);
  py::enum_<ToneCurve>(m, "ToneCurve")
      .value("clamp", ToneCurve::Clamp)
      .value("reinhard", ToneCurve::Reinhard)
      .value("filmic", ToneCurve::Filmic);
  py::enum_<Dither>(m, "Dither")
      .value("none", Dither::None)
      .value("ordered", Dither::Ordered)
      .value("floyd_steinberg", Dither::FloydSteinberg);
  py::enum_<PixelFilter>(m, "PixelFilter")
      .value("box", PixelFilter::Box)
      .value("tent", PixelFilter::Tent);
  py::enum_<Accel>(m, "Accel")
      .value("bvh", Accel::Bvh)
      .value("grid", Accel::Grid)
      .value("none", Accel::None);
  py::enum_<LightPick>(m, "LightPick")
      .value("power", LightPick::Power)
      .value("uniform", LightPick::Uniform);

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
                              py::array_t<float>({3}, p.t.data()));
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

  py::class_<RasterOptions>(m, "RasterOptions")
      .def(kwargs_init<RasterOptions>())
      .def_readwrite("cull", &RasterOptions::cull)
      .def_readwrite("shading", &RasterOptions::shading);
  py::class_<RenderOptions>(m, "RenderOptions")
      .def(kwargs_init<RenderOptions>())
      .def_readwrite("renderer", &RenderOptions::renderer)
      .def_readwrite("width", &RenderOptions::width)
      .def_readwrite("height", &RenderOptions::height)
      .def_readwrite("camera", &RenderOptions::camera)
      .def_readwrite("spp", &RenderOptions::spp)
      .def_readwrite("seed", &RenderOptions::seed)
      .def_readwrite("threads", &RenderOptions::threads)
      .def_readwrite("antialias", &RenderOptions::antialias)
      .def_readwrite("aovs", &RenderOptions::aovs)
      .def_readwrite("max_depth", &RenderOptions::max_depth)
      .def_readwrite("time_budget_s", &RenderOptions::time_budget_s)
      .def_property(
          "exposure", [](const RenderOptions& o) { return o.tone.exposure; },
          [](RenderOptions& o, float v) { o.tone.exposure = v; })
      .def_property(
          "tonemap", [](const RenderOptions& o) { return o.tone.curve; },
          [](RenderOptions& o, ToneCurve v) { o.tone.curve = v; })
      .def_property(
          "dither", [](const RenderOptions& o) { return o.tone.dither; },
          [](RenderOptions& o, Dither v) { o.tone.dither = v; })
      .def_property(
          "cull", [](const RenderOptions& o) { return o.raster.cull; },
          [](RenderOptions& o, Cull v) { o.raster.cull = v; })
      .def_property(
          "shading", [](const RenderOptions& o) { return o.raster.shading; },
          [](RenderOptions& o, std::optional<Shading> v) { o.raster.shading = v; })
      .def_property(
          "pixel_filter", [](const RenderOptions& o) { return o.trace.filter; },
          [](RenderOptions& o, PixelFilter v) { o.trace.filter = v; })
      .def_property(
          "accel", [](const RenderOptions& o) { return o.trace.accel; },
          [](RenderOptions& o, Accel v) { o.trace.accel = v; })
      .def_property(
          "tessellate", [](const RenderOptions& o) { return o.trace.tessellate; },
          [](RenderOptions& o, bool v) { o.trace.tessellate = v; })
      .def_property(
          "light_pick", [](const RenderOptions& o) { return o.trace.light_pick; },
          [](RenderOptions& o, LightPick v) { o.trace.light_pick = v; })
      .def_property(
          "photons", [](const RenderOptions& o) { return o.photon.global_photons; },
          [](RenderOptions& o, int v) { o.photon.global_photons = v; })
      .def_property(
          "caustic_photons", [](const RenderOptions& o) { return o.photon.caustic_photons; },
          [](RenderOptions& o, int v) { o.photon.caustic_photons = v; })
      .def_property(
          "gather", [](const RenderOptions& o) { return o.photon.gather_rays; },
          [](RenderOptions& o, int v) { o.photon.gather_rays = v; })
      .def_property(
          "patch_area", [](const RenderOptions& o) { return o.radiosity.max_patch_area; },
          [](RenderOptions& o, float v) { o.radiosity.max_patch_area = v; })
      .def("unused", [](const RenderOptions& o) { return unused_options(o); });

  py::class_<FrameHandle>(m, "FrameHandle")
      .def_property_readonly("width", [](const FrameHandle& h) { return h.frame->width; })
      .def_property_readonly("height", [](const FrameHandle& h) { return h.frame->height; })
      .def_property_readonly("spp", [](const FrameHandle& h) { return h.frame->stats.spp; })
      .def_property_readonly("ms", [](const FrameHandle& h) { return h.frame->stats.ms_total; })
      .def_property_readonly("report", [](const FrameHandle& h) { return h.frame->stats.report; })
      .def("arrays", [](const FrameHandle& h) { return arrays_of(h.frame); })
      .def("to_srgb8", [](const FrameHandle& h) {
        return srgb8_array(to_srgb8(*h.frame), h.frame->width, h.frame->height);
      });

  py::class_<LoadOptions>(m, "LoadOptions")
      .def(kwargs_init<LoadOptions>())
      .def_readwrite("camera", &LoadOptions::camera)
      .def_readwrite("allow_outside_paths", &LoadOptions::allow_outside_paths);
  py::class_<Scene>(m, "Scene")
      .def(py::init<>())
      .def_static("load", &Scene::load, py::arg("path"), py::arg("options") = LoadOptions{})
      .def_static("demo", &Scene::demo)
      .def("copy", [](const Scene& s) { return Scene(s); })
      .def(
          "add_mesh",
          [](Scene& s, const py::object& vertices, const py::object& faces,
             const py::object& normals, const py::object& uvs, const py::object& colors,
             const std::string& name) {
            const FloatArray v = FloatArray::ensure(vertices);
            const IndexArray f = IndexArray::ensure(faces);
            if (!v || !f) throw Exception("", 0, "add_mesh: vertices and faces must be arrays");
            expect_shape(v, {0, 3}, "vertices");
            expect_shape(f, {0, 3}, "faces");
            MeshArrays a;
            a.name = name;
            a.positions = {v.data(), size_t(v.size())};
            a.indices = {f.data(), size_t(f.size())};
            FloatArray n, uv, c;
            if (!normals.is_none()) {
              n = FloatArray::ensure(normals);
              expect_shape(n, {0, 3}, "normals");
              a.normals = {n.data(), size_t(n.size())};
            }
            if (!uvs.is_none()) {
              uv = FloatArray::ensure(uvs);
              expect_shape(uv, {0, 2}, "uvs");
              a.uvs = {uv.data(), size_t(uv.size())};
            }
            if (!colors.is_none()) {
              c = FloatArray::ensure(colors);
              if (!c || c.ndim() != 2 || (c.shape(1) != 3 && c.shape(1) != 4))
                throw Exception("", 0, "colors: expected an array of shape (N, 3) or (N, 4)");
              a.colors = {c.data(), size_t(c.size())};
              a.color_channels = int(c.shape(1));
            }
            return s.add_mesh(a);
          },
          py::arg("vertices"), py::arg("faces"), py::arg("normals") = py::none(),
          py::arg("uvs") = py::none(), py::arg("colors") = py::none(), py::arg("name") = "")
      .def(
          "add_object",
          [](Scene& s, MeshId mesh, MaterialId material, const py::object& transform,
             const std::string& name) {
            const Matrix4 m = transform.is_none() ? kIdentity : matrix4(transform, "transform");
            return s.add_object(mesh, material, m, name);
          },
          py::arg("mesh"), py::arg("material") = kDefaultMaterial,
          py::arg("transform") = py::none(), py::arg("name") = "")
      .def("add_material", &Scene::add_material)
      .def("set_material", &Scene::set_material)
      .def("set_object_material", &Scene::set_object_material)
      .def("set_object_transform",
           [](Scene& s, ObjectId o, const py::object& t) {
             s.set_object_transform(o, matrix4(t, "transform"));
           })
      .def(
          "add_texture",
          [](Scene& s, const py::array& pixels, bool srgb, const std::string& name) {
            py::object keep;
            return s.add_texture(image_of(pixels, srgb, name, keep));
          },
          py::arg("pixels"), py::arg("srgb") = true, py::arg("name") = "")
      .def("add_light", &Scene::add_light)
      .def("clear_lights", &Scene::clear_lights)
      .def_property("camera", &Scene::camera, &Scene::set_camera)
      .def("set_image_size", &Scene::set_image_size)
      .def("set_background", &Scene::set_background)
      .def("set_ambient_light", &Scene::set_ambient_light)
      .def("set_environment", &Scene::set_environment)
      .def(
          "set_environment_map",
          [](Scene& s, const py::array& pixels, float intensity, float rotation) {
            py::object keep;
            s.set_environment_map(image_of(pixels, false, "environment map", keep), intensity,
                                  rotation);
          },
          py::arg("pixels"), py::arg("intensity") = 1.0f, py::arg("rotation_deg") = 0.0f)
      .def("info", &Scene::info)
      .def("render", &render_scene, py::arg("options"), py::arg("progress") = py::none());

  m.def("load_views", &load_views, py::arg("path"), py::arg("aspect") = 4.0f / 3.0f);
  m.def(
      "to_srgb8",
      [](const py::object& color, float exposure, ToneCurve curve, Dither dither) {
        const FloatArray a = FloatArray::ensure(color);
        if (!a || a.ndim() != 3 || a.shape(2) != 3)
          throw Exception("", 0, "to_srgb8: expected an (H, W, 3) array");
        const int h = int(a.shape(0)), w = int(a.shape(1));
        std::vector<float> rgb(a.data(), a.data() + a.size());
        return srgb8_array(to_srgb8(rgb, w, h, {curve, exposure, dither}), w, h);
      },
      py::arg("color"), py::arg("exposure") = 0.0f, py::arg("tonemap") = ToneCurve::Clamp,
      py::arg("dither") = Dither::None);
}
