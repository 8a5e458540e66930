// The SVG subset (see svg.h, docs/svg.md), the document: pugixml builds the tree; the root's
// size, viewBox and preserveAspectRatio set the drawing's frame; an explicit stack walks the
// elements in document order carrying the current transform and the inherited style; each shape
// becomes scene::Contour lists (svg_path.cpp) mapped by the current transform (SVG 1.1 7.4)
// with its paint resolved (svg_style.cpp).
#include "io/svg.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <sstream>

#include "io/file_access.h"
#include "io/svg_detail.h"

namespace candela::io {
namespace {

using namespace svg_detail;

Contour transformed(Contour c, const Affine2& m) {
  c.start = m.apply(c.start);
  for (PathSegment& s : c.segments) {
    s.c1 = m.apply(s.c1);
    s.c2 = m.apply(s.c2);
    s.to = m.apply(s.to);
  }
  return c;
}

Rgba with_alpha(Rgba c, double a) {
  c.a = static_cast<float>(c.a * a);
  return c;
}

}  // namespace

std::optional<scene::Rgba> parse_svg_color(const std::string& text) {
  return parse_color(text);
}

Result<scene::Drawing> parse_svg(const std::string& text, const std::string& name,
                                 SvgLoadStats* stats_out, Budget* budget_in) {
  SvgLoadStats local;
  SvgLoadStats& stats = stats_out ? *stats_out : local;
  Budget local_budget;
  Budget& budget = budget_in ? *budget_in : local_budget;
  Context cx{name, text, stats, {}};
  // pugixml's copy of the text and its tree (a node or attribute is about 40 to 64 bytes; "<g/>"
  // is four bytes of text).
  if (auto ok = budget.charge(saturating_mul(text.size(), kXmlTreePerTextByte), name,
                              "the XML tree of " + format_bytes(text.size()) + " of text");
      !ok)
    return ok.error();
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed) {
    const int line =
        1 + static_cast<int>(std::count(
                text.begin(), text.begin() + std::clamp<ptrdiff_t>(parsed.offset, 0, text.size()),
                '\n'));
    return Error{name, line, std::string("malformed XML: ") + parsed.description()};
  }
  const pugi::xml_node root = doc.document_element();
  if (std::strcmp(root.name(), "svg") != 0)
    return Error{name, root ? cx.line_of(root) : 0, "the root element is not <svg>"};
  scene::Drawing d;
  const auto w = root.attribute("width"), h = root.attribute("height"),
             vb = root.attribute("viewBox");
  std::optional<double> width = w ? length(w.value()) : std::nullopt,
                        height = h ? length(h.value()) : std::nullopt;
  if ((w && !width) || (h && !height))
    return Error{name, cx.line_of(root),
                 "bad width or height (numbers with px, pt, pc, mm, cm or in)"};
  if (vb) {
    const auto v = number_list(vb.value());
    if (!v || v->size() != 4)
      return Error{name, cx.line_of(root), std::string("bad viewBox '") + vb.value() + "'"};
    d.view_x = (*v)[0], d.view_y = (*v)[1], d.view_width = (*v)[2], d.view_height = (*v)[3];
    if (!(d.view_width > 0 && d.view_height > 0) ||
        !std::isfinite(d.view_width * d.view_height * d.view_x * d.view_y))
      return Error{
          name, cx.line_of(root),
          std::string("viewBox '") + vb.value() + "' has a zero, negative or non-finite size"};
  }
  d.width = width.value_or(vb ? d.view_width : 300);
  d.height = height.value_or(vb ? d.view_height : 150);
  if (!(d.width > 0 && d.height > 0 && std::isfinite(d.width) && std::isfinite(d.height)))
    return Error{name, cx.line_of(root), "width and height must be positive and finite"};
  if (!vb) d.view_width = d.width, d.view_height = d.height;
  // preserveAspectRatio: the default xMidYMid meet, by growing the viewBox to the output's aspect.
  if (std::string(root.attribute("preserveAspectRatio").as_string("xMidYMid")).rfind("none", 0) !=
      0) {
    const double s = std::min(d.width / d.view_width, d.height / d.view_height);
    const double vw = d.width / s, vh = d.height / s;
    d.view_x -= (vw - d.view_width) / 2;
    d.view_y -= (vh - d.view_height) / 2;
    d.view_width = vw;
    d.view_height = vh;
  }
  struct Frame {
    pugi::xml_node node;
    Affine2 user_from_local;
    Style style;
  };
  std::vector<Frame> stack;
  Style root_style;
  apply_style(cx, root, root_style);
  for (pugi::xml_node c = root.last_child(); c; c = c.previous_sibling())
    if (c.type() == pugi::node_element) stack.push_back({c, Affine2{}, root_style});
  while (!stack.empty()) {
    Frame f = std::move(stack.back());
    stack.pop_back();
    ++stats.elements;
    const std::string kind = f.node.name();
    Affine2 m = f.user_from_local;
    if (auto t = f.node.attribute("transform")) {
      if (auto parsed_t = parse_transform(t.value()))
        m = m * *parsed_t;
      else {
        cx.warn(f.node, "<" + kind + "> skipped: bad transform '" + t.value() + "'");
        ++stats.shapes_skipped;
        continue;
      }
    }
    Style style = f.style;
    if (kind == "g") {
      apply_style(cx, f.node, style);
      for (pugi::xml_node c = f.node.last_child(); c; c = c.previous_sibling())
        if (c.type() == pugi::node_element) stack.push_back({c, m, style});
      continue;
    }
    static const std::set<std::string> kShapes = {"rect",     "circle",  "ellipse", "line",
                                                  "polyline", "polygon", "path"};
    if (!kShapes.count(kind)) {
      if (kind == "title" || kind == "desc" || kind == "metadata") continue;  // not rendered
      ++stats.elements_skipped;
      if (cx.warned_kinds.insert(kind).second)
        cx.warn(f.node, "unsupported element <" + kind + "> skipped (warned once per kind)");
      continue;
    }
    apply_style(cx, f.node, style);
    PathBuilder b;
    b.budget = &budget;
    b.file = name;
    if (std::string e = shape_contours(f.node, kind, b); !e.empty()) {
      const bool is_path = e.rfind("path data", 0) == 0;
      cx.warn(f.node, "<" + kind + "> " + (is_path ? e + " (drawn up to there)" : "skipped: " + e));
      if (!is_path) {
        ++stats.shapes_skipped;
        continue;
      }
      ++stats.path_errors;
    }
    if (!b.finish()) return *b.over_budget;
    if (b.contours.empty()) continue;
    scene::DrawItem item;
    item.contours.reserve(b.contours.size());
    for (Contour& c : b.contours) item.contours.push_back(transformed(std::move(c), m));
    if (style.fill && kind != "line")  // a line encloses nothing
      item.fill = with_alpha(*style.fill, style.fill_opacity * style.opacity);
    item.fill_rule = style.fill_rule;
    if (style.stroke && style.stroke_width > 0) {
      const double scale = std::sqrt(std::fabs(m.determinant()));
      item.stroke =
          scene::StrokeStyle{with_alpha(*style.stroke, style.stroke_opacity * style.opacity),
                             style.stroke_width * scale, style.join, style.cap, style.miter_limit};
    }
    if (item.fill || item.stroke) d.items.push_back(std::move(item));
  }
  return d;
}

Result<scene::Drawing> load_svg(const std::string& path, SvgLoadStats* stats,
                                const Limits& limits) {
  try {
    Budget budget(limits);
    auto text = read_file(path, "SVG file", budget);
    if (!text) return text.error();
    return parse_svg(*text, path, stats, &budget);
  } catch (const std::exception& e) {  // allocation failure
    return Error{path, 0, std::string("cannot load SVG file: ") + e.what()};
  }
}

}  // namespace candela::io