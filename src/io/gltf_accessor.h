// Reading glTF accessors (glTF 2.0 spec, section 3.6 "Binary data storage") with full bounds
// checking, for the glTF importer (io/gltf.cpp); not a public interface of io/.
#pragma once
#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/result.h"

namespace candela::io::gltf_detail {

// Elements of accessor `index` as floats, `components` per element (1..4), normalized integer
// components mapped to [0, 1] or [-1, 1] as the spec says, other integers converted as they are.
// Checks: the accessor, its bufferView and buffer exist; its type has `components` components;
// its component type is known (and, when float_only, FLOAT); byteStride >= element size;
// accessor offset + stride * (count - 1) + element size lies within the bufferView, and the
// bufferView within the buffer. An accessor without a bufferView reads as zeros; sparse
// substitution is applied with the same checks. `what` names the accessor in errors. The
// elements are charged to the budget before they are allocated (an accessor without a
// bufferView, or a sparse one, may declare any count without the data to back it).
Result<std::vector<float>> read_floats(const tinygltf::Model& model, int index, int components,
                                       const std::string& what, Budget& budget);

// Index data: a SCALAR accessor of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT.
Result<std::vector<uint32_t>> read_indices(const tinygltf::Model& model, int index,
                                           const std::string& what, Budget& budget);

}  // namespace candela::io::gltf_detail
