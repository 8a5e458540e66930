// Conversions from floating point that are defined for every input. A double outside float
// range, or a float or double outside the range of an integer type, is undefined behaviour when
// converted with a plain cast (C++ [conv.fpint], [conv.double]); input files can hold any value,
// so every such conversion of a value that came from a file goes through here.
#pragma once
#include <cfloat>
#include <cmath>
#include <limits>
#include <optional>

namespace candela {

// The nearest float, with values beyond float range becoming +-infinity (as IEEE rounding
// would) instead of undefined behaviour; NaN stays NaN.
inline float to_float(double v) {
  if (v > double(FLT_MAX)) return std::numeric_limits<float>::infinity();
  if (v < -double(FLT_MAX)) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(v);
}

// v truncated toward zero and clamped to [lo, hi]; NaN gives lo.
template <class Int>
Int clamp_to_int(double v, Int lo, Int hi) {
  if (!(v >= double(lo))) return lo;
  if (v >= double(hi)) return hi;
  return static_cast<Int>(v);
}

// v when it is a whole number within Int's range, else nullopt.
template <class Int>
std::optional<Int> exact_int(double v) {
  constexpr double lo = double(std::numeric_limits<Int>::min());
  // hi + 1 is a power of two, exact in double; hi itself may not be (2^63 - 1).
  constexpr double hi_plus_1 = double(std::numeric_limits<Int>::max() / 2 + 1) * 2.0;
  if (!(v >= lo && v < hi_plus_1) || v != std::floor(v)) return std::nullopt;
  return static_cast<Int>(v);
}

}  // namespace candela
