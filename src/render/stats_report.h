// The --stats texts of every renderer (FrameStats::report): what each stage did and how long it
// took, formatted once here for the CLI and anyone else who prints them.
#pragma once
#include <candela/render.h>

#include <string>

#include "light/radiosity.h"
#include "light/render_gi.h"
#include "raster/pipeline.h"
#include "trace/render.h"

namespace candela::api {

std::string raster_report(const raster::RasterStats& stats, int threads);
std::string whitted_report(const trace::TraceStats& stats, Accel accel);
std::string gi_report(const light::GiStats& stats);

struct RadiosityReport {
  light::RadiosityStats stats;
  const light::RadiositySolution* solution = nullptr;
  std::string loaded_from;  // a saved solution, or "" when solved
  float max_patch_area = 0, threshold = 0;
  int width = 0, height = 0;
  double ms_draw = 0;
};
std::string radiosity_report(const RadiosityReport& r);

}  // namespace candela::api
