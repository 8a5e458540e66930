// The saved radiosity solution (--save-radiosity / --load-radiosity), so a solve renders from any
// viewpoint without re-solving. In: the solution's surfaces (light/radiosity.h: world-space meshes
// with radiance per vertex in colors). Out: a text file, or the surfaces read back. Format
// (whitespace-separated, floats with 9 significant digits so that a float survives the round trip
// exactly):
//   candela-radiosity 1
//   surfaces S
//   then S times:  surface V T
//                  V lines "x y z nx ny nz r g b"  (world-space position, normal, radiance)
//                  T lines "a b c"                 (vertex indices, counter-clockwise)
#pragma once
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/result.h"
#include "scene/scene.h"

namespace candela::io {

// Written atomically (io/atomic_write.h).
Status save_radiosity(const std::string& path, const std::vector<scene::Mesh>& surfaces);
// Read by the checked reader (io/file_access.h). Errors: unreadable file, wrong header or
// version, a surface that declares more vertices or triangles than the rest of the file can
// hold (or than the memory budget allows), truncated data, out-of-range indices.
Result<std::vector<scene::Mesh>> load_radiosity(const std::string& path, const Limits& limits = {});

}  // namespace candela::io
