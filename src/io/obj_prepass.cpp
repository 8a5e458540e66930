// The OBJ pre-pass (see obj_prepass.h): one pass over the lines, mirroring tinyobjloader's
// tokenizer (parseTriple: v, v/t, v//n, v/t/n; atoi-style indices) for the face statements.
#include "io/obj_prepass.h"

#include <climits>

namespace candela::io::obj_detail {
namespace {

constexpr size_t kMaxFaceCorners = 255;  // tinyobjloader's num_face_vertices is a byte

bool is_space(char c) {
  return c == ' ' || c == '\t';
}
bool is_line_end(char c) {
  return c == '\r' || c == '\n' || c == '\0';
}

// Reads an OBJ index as tinyobjloader's atoi would, at s[i]; false when it would be 0
// (missing, not a number, literally 0) or outside int range (undefined behaviour in atoi).
bool read_index(std::string_view s, size_t& i) {
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;  // negative: relative to the end
  long long v = 0;
  size_t digits = 0;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
    v = v * 10 + (s[i++] - '0');
    if (v > INT_MAX) return false;
    ++digits;
  }
  // tinyobjloader then skips to the next '/', space or line end.
  while (i < s.size() && s[i] != '/' && !is_space(s[i]) && !is_line_end(s[i])) ++i;
  return digits > 0 && v != 0;
}

// Mirrors tinyobjloader's parseTriple: v, v/t, v//n, v/t/n. False when any present index is 0.
bool corner_ok(std::string_view s, size_t& i) {
  if (!read_index(s, i)) return false;
  if (i >= s.size() || s[i] != '/') return true;
  ++i;
  if (i < s.size() && s[i] == '/') {
    ++i;
    return read_index(s, i);
  }
  if (!read_index(s, i)) return false;
  if (i >= s.size() || s[i] != '/') return true;
  ++i;
  return read_index(s, i);
}

// Checks one line (without its '\n'); returns true when it is to be kept.
bool keep_line(std::string_view line, Prepass& out) {
  size_t i = 0;
  while (i < line.size() && is_space(line[i])) ++i;
  if (i + 1 >= line.size()) return true;
  const char kind = line[i];
  if (kind == 'v' && i + 2 < line.size() && is_space(line[i + 2])) {
    out.normals += line[i + 1] == 'n';
    out.texcoords += line[i + 1] == 't';
    return true;
  }
  if (!is_space(line[i + 1])) return true;
  if (kind == 'v') {
    ++out.vertices;
    return true;
  }
  if (kind == 'l' || kind == 'p' || kind == 't') {
    ++(kind == 't' ? out.tags : out.points_lines);
    return false;
  }
  if (kind != 'f') return true;
  i += 2;
  while (i < line.size() && is_space(line[i])) ++i;
  size_t corners = 0;
  bool ok = true;
  while (i < line.size() && !is_line_end(line[i])) {
    if (!corner_ok(line, i)) ok = false;
    ++corners;
    while (i < line.size() && (is_space(line[i]) || line[i] == '\r')) ++i;
    if (!ok) break;
  }
  if (!ok) {
    ++out.faces_bad_index;
    return false;
  }
  if (corners > kMaxFaceCorners) {
    ++out.faces_too_many_corners;
    return false;
  }
  if (corners < 3) {
    ++out.faces_too_few_corners;
    return false;
  }
  ++out.faces;
  out.corners += corners;
  out.triangles += corners - 2;
  return true;
}

}  // namespace

std::string_view strip_bom(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

Prepass prepass(std::string_view text) {
  Prepass out;
  const std::string_view body = strip_bom(text);
  out.had_bom = body.size() != text.size();
  out.text.reserve(body.size() + 1);
  size_t start = 0;
  while (start < body.size()) {
    size_t end = body.find('\n', start);
    if (end == std::string_view::npos) end = body.size();
    const std::string_view line = body.substr(start, end - start);
    if (keep_line(line, out))
      out.text.append(line);
    else
      out.text += '#';
    out.text += '\n';
    start = end + 1;
  }
  return out;
}

}  // namespace candela::io::obj_detail
