// Stage 8, hidden-surface removal by the z-buffer: a 32-bit float depth per pixel, cleared to
// the far value 1, compared with the fragment's window depth by the configured function.
#pragma once
#include "raster/pipeline.h"

namespace candela::raster {

inline bool depth_passes(DepthFunc f, float z, float stored) {
  switch (f) {
    case DepthFunc::Less:
      return z < stored;
    case DepthFunc::LessEqual:
      return z <= stored;
    case DepthFunc::Greater:
      return z > stored;
    case DepthFunc::GreaterEqual:
      return z >= stored;
    case DepthFunc::Equal:
      return z == stored;
    case DepthFunc::Always:
      return true;
  }
  return false;
}

}  // namespace candela::raster
