// Progress of a render: the callback gets the fraction done of a stage ("raster", "whitted",
// "path", "photon", "photons", "radiosity", "aovs", ...) and answers true to go on, false to
// cancel (render then throws candela::Cancelled). It is called from the render's own threads,
// one call at a time, a few times a second at most; it must not call back into the render.
#pragma once
#include <functional>
#include <string>

namespace candela {

using ProgressCallback = std::function<bool(double fraction, const std::string& stage)>;

}  // namespace candela
