// glTF accessors: a Model and an accessor index in, the elements as floats or indices out.
// Rule: glTF 2.0, 3.6.2 (accessors, byte strides, normalized integers, sparse accessors); every
// offset is checked in 64-bit arithmetic so that no read leaves the buffer, whatever the file says.
#include "io/gltf_accessor.h"

#include <algorithm>
#include <cstring>

namespace candela::io::gltf_detail {
namespace {

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int type_components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

float read_component(const uint8_t* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      uint8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? v / 255.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
      int32_t v;
      std::memcpy(&v, p, 4);
      return float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return float(v);
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// A checked window of bytes: `count` elements of `elem` bytes, `stride` apart.
struct Span {
  const uint8_t* data = nullptr;
  uint64_t stride = 0;
};

// The bytes of `count` elements of `elem_size` bytes at `offset` in bufferView `view`
// (stride: the view's byteStride, or tightly packed when allow_stride is false or it is 0).
Result<Span> view_span(const tinygltf::Model& model, int view, uint64_t offset, uint64_t count,
                       uint64_t elem_size, bool allow_stride, const std::string& what) {
  if (view < 0 || static_cast<size_t>(view) >= model.bufferViews.size())
    return Error{"", 0, what + ": bufferView " + std::to_string(view) + " does not exist"};
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<size_t>(view)];
  if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size())
    return Error{"", 0, what + ": buffer " + std::to_string(bv.buffer) + " does not exist"};
  const tinygltf::Buffer& buf = model.buffers[static_cast<size_t>(bv.buffer)];
  const uint64_t size = buf.data.size();
  if (bv.byteOffset > size || bv.byteLength > size - bv.byteOffset)
    return Error{"", 0,
                 what + ": bufferView " + std::to_string(view) + " (offset " +
                     std::to_string(bv.byteOffset) + ", length " + std::to_string(bv.byteLength) +
                     ") lies outside its buffer of " + std::to_string(size) +
                     " bytes (missing or short buffer?)"};
  const uint64_t stride = allow_stride && bv.byteStride ? bv.byteStride : elem_size;
  if (stride < elem_size || stride > 252)
    return Error{"", 0,
                 what + ": byteStride " + std::to_string(stride) +
                     " is smaller than the element (" + std::to_string(elem_size) +
                     " bytes) or above 252"};
  if (count > 0) {
    // offset + stride * (count - 1) + elem_size <= byteLength, without overflow.
    const uint64_t len = bv.byteLength;
    if (offset > len || (count - 1) > (len - offset) / stride ||
        stride * (count - 1) + elem_size > len - offset)
      return Error{"", 0,
                   what + ": " + std::to_string(count) + " elements of " +
                       std::to_string(elem_size) + " bytes (stride " + std::to_string(stride) +
                       ") from offset " + std::to_string(offset) + " overrun bufferView " +
                       std::to_string(view) + " of " + std::to_string(len) + " bytes"};
  }
  return Span{buf.data.data() + bv.byteOffset + offset, stride};
}

Result<const tinygltf::Accessor*> find_accessor(const tinygltf::Model& model, int index,
                                                const std::string& what) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size())
    return Error{"", 0, what + ": accessor " + std::to_string(index) + " does not exist"};
  return &model.accessors[static_cast<size_t>(index)];
}

}  // namespace

Result<std::vector<float>> read_floats(const tinygltf::Model& model, int index, int components,
                                       const std::string& what, Budget& budget) {
  auto acc = find_accessor(model, index, what);
  if (!acc) return acc.error();
  const tinygltf::Accessor& a = **acc;
  const int csize = component_size(a.componentType);
  if (csize == 0)
    return Error{"", 0, what + ": unknown componentType " + std::to_string(a.componentType)};
  if (type_components(a.type) != components)
    return Error{"", 0,
                 what + ": accessor " + std::to_string(index) + " has " +
                     std::to_string(type_components(a.type)) + " components per element, " +
                     std::to_string(components) + " expected"};
  const uint64_t elem = uint64_t(csize) * uint64_t(components);
  // Check the span before allocating, so that a huge declared count costs nothing.
  Span span;
  if (a.bufferView >= 0) {
    auto checked = view_span(model, a.bufferView, a.byteOffset, a.count, elem, true, what);
    if (!checked) return checked.error();
    span = *checked;
  }
  if (auto ok = budget.charge(
          saturating_mul(a.count, uint64_t(components) * sizeof(float)), "",
          what + ": accessor " + std::to_string(index) + " of count " + std::to_string(a.count));
      !ok)
    return ok.error();
  std::vector<float> out(a.count * size_t(components), 0.0f);
  if (a.bufferView >= 0)
    for (size_t i = 0; i < a.count; ++i) {
      const uint8_t* p = span.data + i * span.stride;
      for (int c = 0; c < components; ++c)
        out[i * size_t(components) + size_t(c)] =
            read_component(p + c * csize, a.componentType, a.normalized);
    }
  if (a.sparse.isSparse) {
    const auto& s = a.sparse;
    if (s.count < 0 || uint64_t(s.count) > a.count)
      return Error{"", 0, what + ": sparse count " + std::to_string(s.count) + " out of range"};
    const int isize = component_size(s.indices.componentType);
    // Sparse indices are unsigned (glTF 2.0 5.5.1: UNSIGNED_BYTE, _SHORT or _INT).
    if (isize == 0 ||
        (s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
         s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
         s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) ||
        s.indices.byteOffset < 0 || s.values.byteOffset < 0)
      return Error{"", 0, what + ": bad sparse indices"};
    auto ispan = view_span(model, s.indices.bufferView, uint64_t(s.indices.byteOffset),
                           uint64_t(s.count), uint64_t(isize), false, what + " (sparse indices)");
    if (!ispan) return ispan.error();
    auto vspan = view_span(model, s.values.bufferView, uint64_t(s.values.byteOffset),
                           uint64_t(s.count), elem, false, what + " (sparse values)");
    if (!vspan) return vspan.error();
    for (int k = 0; k < s.count; ++k) {
      const uint8_t* ip = ispan->data + size_t(k) * size_t(isize);
      uint64_t i = 0;
      if (isize == 1) {
        i = *ip;
      } else if (isize == 2) {
        uint16_t v;
        std::memcpy(&v, ip, 2);
        i = v;
      } else {
        uint32_t v;
        std::memcpy(&v, ip, 4);
        i = v;
      }
      if (i >= a.count)
        return Error{"", 0, what + ": sparse index " + std::to_string(i) + " out of range"};
      const uint8_t* p = vspan->data + size_t(k) * elem;
      for (int c = 0; c < components; ++c)
        out[i * size_t(components) + size_t(c)] =
            read_component(p + c * csize, a.componentType, a.normalized);
    }
  }
  return out;
}

Result<std::vector<uint32_t>> read_indices(const tinygltf::Model& model, int index,
                                           const std::string& what, Budget& budget) {
  auto acc = find_accessor(model, index, what);
  if (!acc) return acc.error();
  const tinygltf::Accessor& a = **acc;
  if (a.type != TINYGLTF_TYPE_SCALAR)
    return Error{"", 0, what + ": index accessor " + std::to_string(index) + " is not SCALAR"};
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    return Error{"", 0,
                 what + ": index accessor " + std::to_string(index) + " has componentType " +
                     std::to_string(a.componentType) + " (must be an unsigned integer type)"};
  if (a.sparse.isSparse) {
    // Rare for indices: read through the float path (exact below 2^24) is not good enough for
    // large meshes, so refuse rather than guess.
    return Error{"", 0, what + ": sparse index accessors are not supported"};
  }
  const uint64_t csize = uint64_t(component_size(a.componentType));
  Span span;
  if (a.bufferView >= 0) {
    auto checked = view_span(model, a.bufferView, a.byteOffset, a.count, csize, false, what);
    if (!checked) return checked.error();
    span = *checked;
  }
  if (auto ok = budget.charge(saturating_mul(a.count, sizeof(uint32_t)), "",
                              what + ": index accessor " + std::to_string(index) + " of count " +
                                  std::to_string(a.count));
      !ok)
    return ok.error();
  if (a.bufferView < 0) return std::vector<uint32_t>(a.count, 0u);  // all zeros, as the spec says
  std::vector<uint32_t> out(a.count);
  for (size_t i = 0; i < a.count; ++i) {
    const uint8_t* p = span.data + i * csize;
    if (csize == 1) {
      out[i] = *p;
    } else if (csize == 2) {
      uint16_t v;
      std::memcpy(&v, p, 2);
      out[i] = v;
    } else {
      std::memcpy(&out[i], p, 4);
    }
  }
  return out;
}

}  // namespace candela::io::gltf_detail
