// Default framing, the scene's policy when a file brings no camera: a Scene in, its camera (and
// a light when it has none) set so that the whole scene is in view (frame_scene.cpp).
#pragma once
#include "scene/scene.h"

namespace candela::scene {

// A camera framing the scene's world bounds (every drawn mesh, through the node transforms):
// 45 degree vertical field of view, looking at the bounds' centre from the front (+z), a little
// from above and the right, the bounding sphere fitting the narrower of the two fields of view
// for an image of the given aspect (width / height); near and far around the sphere. When the
// scene has no lights, adds a white directional light from the upper left behind the camera.
// An empty scene frames the unit cube at the origin.
void frame_scene_default(Scene& scene, float aspect);

}  // namespace candela::scene
