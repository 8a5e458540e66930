// The SVG subset (docs/svg.md) to a scene::Drawing, through pugixml. The only place that reads
// SVG. In: a file (or its text). Out: the drawing with every transform applied and paints
// resolved, or an Error naming the file and line (malformed XML, no <svg> root, a bad or
// zero-size viewBox or size). Everything else that is wrong is data, skipped and counted:
// unknown elements (one warning per element kind), shapes with bad or negative sizes, path
// data with garbage (drawn up to the first error, as SVG 1.1 F.2 says). The document tree is
// walked with an explicit stack, so nesting depth is bounded only by memory.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/result.h"
#include "scene/drawing.h"

namespace candela::io {

struct SvgLoadStats {
  std::vector<std::string> warnings;  // at most kMaxSvgWarnings, then warnings_dropped counts
  size_t warnings_dropped = 0;
  size_t elements = 0;          // elements visited
  size_t elements_skipped = 0;  // unknown kinds (and their subtrees' roots)
  size_t shapes_skipped = 0;    // known shapes with unusable attributes
  size_t path_errors = 0;       // path data cut short at garbage
};
constexpr size_t kMaxSvgWarnings = 64;

// The XML tree (up to kXmlTreePerTextByte times the text) and the path segments are charged to
// the budget (null: a fresh one with the default limits) before they are built.
Result<scene::Drawing> parse_svg(const std::string& text, const std::string& name = "<svg>",
                                 SvgLoadStats* stats = nullptr, Budget* budget = nullptr);
// Read by the checked reader (io/file_access.h: regular files only, size limit).
Result<scene::Drawing> load_svg(const std::string& path, SvgLoadStats* stats = nullptr,
                                const Limits& limits = {});
constexpr uint64_t kXmlTreePerTextByte = 20;

// An SVG colour (#rgb, #rrggbb, rgb(r, g, b) with numbers or percentages, or a colour name of
// docs/svg.md), sRGB with alpha 1; nullopt for anything else.
std::optional<scene::Rgba> parse_svg_color(const std::string& text);

}  // namespace candela::io
