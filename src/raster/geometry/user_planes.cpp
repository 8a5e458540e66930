// World-space clip planes to clip space (see user_planes.h).
#include "raster/geometry/user_planes.h"

namespace candela::raster {

UserClipPlanes clip_space_planes(const scene::WorldClipPlanes& world, const Mat4& world_from_clip) {
  UserClipPlanes out;
  out.count = world.count;
  for (int k = 0; k < world.count; ++k)
    out.plane[k] = scene::plane_times(world.plane[k], world_from_clip);
  return out;
}

}  // namespace candela::raster
