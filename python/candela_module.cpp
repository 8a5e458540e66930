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

#include "module_util.h"

namespace py = pybind11;
using namespace candela;
using namespace candela::python;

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

  bind_scene_types(m);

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

  py::class_<LoadLimits>(m, "LoadLimits")
      .def(kwargs_init<LoadLimits>())
      .def_readwrite("max_file_bytes", &LoadLimits::max_file_bytes)
      .def_readwrite("max_memory_bytes", &LoadLimits::max_memory_bytes)
      .def_readwrite("max_instances", &LoadLimits::max_instances)
      .def_readwrite("max_triangles", &LoadLimits::max_triangles)
      .def_readwrite("max_texture_size", &LoadLimits::max_texture_size);
  py::class_<LoadOptions>(m, "LoadOptions")
      .def(kwargs_init<LoadOptions>())
      .def_readwrite("camera", &LoadOptions::camera)
      .def_readwrite("allow_outside_paths", &LoadOptions::allow_outside_paths)
      .def_readwrite("strict", &LoadOptions::strict)
      .def_readwrite("limits", &LoadOptions::limits);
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
      .def(
          "ignored_features",
          [](const Scene& s, Renderer r) { return ignored_scene_features(s, r); },
          py::arg("renderer"))
      .def("render", &render_scene, py::arg("options"), py::arg("progress") = py::none());

  m.def(
      "load_views", [](const std::string& path, float aspect) { return load_views(path, aspect); },
      py::arg("path"), py::arg("aspect") = 4.0f / 3.0f);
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
