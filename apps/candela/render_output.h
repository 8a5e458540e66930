// The files of `candela render`: the picture (-o), the linear colour (--hdr),
// the depth image
// (--depth) and the AOVs (--aov-out), per view of a --views file (OUT_007.png
// for view 7).
#pragma once
#include <candela/candela.h>

#include <string>
#include <vector>

#include "render_command.h"

namespace candela::app {

bool has_extension(const std::string& path,
                   const std::string& ext);  // case-insensitive
bool output_extension_ok(const std::string& path);
std::string strip_extension(const std::string& path);
// out.png -> out_007.png for view 7 of several.
std::string view_path(const std::string& path, size_t index, size_t count);

// aovs: what --aov asked for (the frame may hold the depth for --depth
// besides).
void write_outputs(Frame& frame, const RenderCommand& c, const std::vector<Aov>& aovs, size_t view,
                   size_t views);

}  // namespace candela::app
