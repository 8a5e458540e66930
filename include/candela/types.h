// Plain value types of the candela API: small fixed-size vectors and 4x4 matrices as std::array
// (so arrays from any math library or numpy convert by copying floats), and the typed ids the
// scene hands out. Matrices are row-major: m[4 * row + col], points are columns (p' = M p), so
// the translation is m[3], m[7], m[11].
#pragma once
#include <candela/export.h>

#include <array>
#include <cstdint>

namespace candela {

using Float2 = std::array<float, 2>;
using Float3 = std::array<float, 3>;
using Matrix3 = std::array<float, 9>;   // row-major
using Matrix4 = std::array<float, 16>;  // row-major

constexpr Matrix4 kIdentity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

CANDELA_API Matrix4 translation(Float3 offset);
CANDELA_API Matrix4 scaling(Float3 factors);
// Counter-clockwise by `degrees` about `axis` (any length but zero), looking down the axis.
CANDELA_API Matrix4 rotation(Float3 axis, float degrees);
CANDELA_API Matrix4 multiply(const Matrix4& a, const Matrix4& b);  // a * b

// Ids are what the scene hands out and what the id AOVs hold (0 there: no surface).
// MeshId: index of a mesh; ObjectId: 1 + index of the scene node drawing it; MaterialId:
// 1 + index of the material (kDefaultMaterial, 1, is every scene's first material).
using MeshId = uint32_t;
using ObjectId = uint32_t;
using MaterialId = uint32_t;
using TextureId = uint32_t;
constexpr MaterialId kDefaultMaterial = 1;
constexpr TextureId kNoTexture = UINT32_MAX;

}  // namespace candela
