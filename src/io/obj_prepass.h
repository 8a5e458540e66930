// The OBJ pre-pass, for the OBJ loader (io/obj.cpp); not a public interface of io/. The text of
// an OBJ in, the text tinyobjloader gets out, with what would be refused, mis-stored or silently
// wrong removed, so that one bad face never costs the whole file:
// - a UTF-8 byte-order mark (it would hide the first statement: "\xEF\xBB\xBFv 0 0 0" is not a
//   vertex to tinyobjloader);
// - faces with an index of 0, a non-number or one outside int range (undefined behaviour in
//   tinyobjloader's atoi), faces with fewer than 3 or more than 255 corners (tinyobjloader stores
//   the corner count in a byte);
// - lines (l), points (p) and subdivision tags (t).
// Removed lines become comments, so the line numbers of tinyobjloader's messages stay right.
// The pass also counts the statements, from which the loader charges the memory tinyobjloader
// and the meshes will take before they take it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace candela::io::obj_detail {

struct Prepass {
  std::string text;
  bool had_bom = false;
  size_t faces_bad_index = 0;
  size_t faces_too_few_corners = 0;
  size_t faces_too_many_corners = 0;
  size_t points_lines = 0;  // l and p statements
  size_t tags = 0;          // t statements
  // What is kept, for the memory estimate.
  uint64_t vertices = 0, normals = 0, texcoords = 0, faces = 0, corners = 0, triangles = 0;

  size_t faces_dropped() const {
    return faces_bad_index + faces_too_few_corners + faces_too_many_corners;
  }
};

Prepass prepass(std::string_view text);

// Removes a leading UTF-8 byte-order mark (also for MTL files).
std::string_view strip_bom(std::string_view text);

}  // namespace candela::io::obj_detail
