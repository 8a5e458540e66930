// What the module's binding files share: numpy array types and shape checks, matrices from
// arrays, and classes built from keyword arguments naming their fields.
#pragma once
#include <candela/candela.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <initializer_list>
#include <string>

namespace candela::python {
namespace py = pybind11;

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<uint32_t, py::array::c_style | py::array::forcecast>;

inline void expect_shape(const py::array& a, std::initializer_list<py::ssize_t> tail,
                         const char* what) {
  const auto* t = tail.begin();
  bool ok = a.ndim() == py::ssize_t(tail.size());
  for (py::ssize_t i = 1; ok && i < a.ndim(); ++i) ok = a.shape(i) == t[i];
  if (!ok) {
    std::string s = "(N";
    for (size_t i = 1; i < tail.size(); ++i) s += ", " + std::to_string(t[i]);
    throw Exception("", 0, std::string(what) + ": expected an array of shape " + s + ")");
  }
}

inline Matrix3 matrix3(const py::object& o, const char* what) {
  const FloatArray a = FloatArray::ensure(o);
  if (!a || a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3)
    throw Exception("", 0, std::string(what) + ": expected a 3x3 array");
  Matrix3 m;
  for (size_t i = 0; i < 9; ++i) m[i] = a.data()[i];
  return m;
}

inline Matrix4 matrix4(const py::object& o, const char* what) {
  const FloatArray a = FloatArray::ensure(o);
  if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw Exception("", 0, std::string(what) + ": expected a 4x4 array");
  Matrix4 m;
  for (size_t i = 0; i < 16; ++i) m[i] = a.data()[i];
  return m;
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

// The bindings of the scene's value types (textures, materials, lights, cameras, scene info).
void bind_scene_types(py::module_& m);

}  // namespace candela::python
