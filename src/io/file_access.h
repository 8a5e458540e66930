// Every file io/ reads goes through here, so that two rules hold for every format in one place:
// - Only regular files are read (a device such as /dev/zero, a FIFO, a socket or a folder is
//   refused by name), at most Limits::max_file_bytes, and the bytes are charged to the load's
//   memory budget before they are read.
// - A file that a scene, model or document refers to (a JSON scene's mesh and environment map,
//   an OBJ's mtllib and map_Kd, a glTF's buffers and images) must lie inside the referring
//   file's folder: an absolute path, a path that climbs out with "..", or one that leaves the
//   folder through a symbolic link is refused unless allow_outside_paths (the CLI's
//   --allow-outside-paths). The error names the referring file, the key and the path.
#pragma once
#include <string>

#include "core/limits.h"
#include "core/result.h"

namespace candela::io {

// The whole file. `what` names its kind in errors ("scene file", "texture"): missing,
// unreadable, not a regular file, larger than the file size limit, over the memory budget.
Result<std::string> read_file(const std::string& path, const std::string& what, Budget& budget);

// True when `path` (resolved through symbolic links as far as it exists) lies inside `folder`.
bool is_inside(const std::string& folder, const std::string& path);

// A reference `name` written in `referrer` under `key` (e.g. "mtllib", "images[0].uri"),
// relative to `base_dir` (the referrer's folder): the path to open, or, unless allow_outside,
// an Error{referrer, 0, "<key> \"<name>\": refused: ..."} for an absolute path, a path that
// climbs out of base_dir with "..", or one that resolves outside it through a symbolic link.
Result<std::string> resolve_reference(const std::string& base_dir, const std::string& name,
                                      bool allow_outside, const std::string& referrer,
                                      const std::string& key);

// Text formats (JSON scenes and views): a NUL byte anywhere is an Error naming the file, the line
// and the offset (nlohmann's lexer would take it for the end of the text and accept what
// follows unread).
Status check_text_has_no_nul(const std::string& text, const std::string& path);

// A parsed JSON tree takes up to this many times the text's size (an empty array, "[]," in three
// bytes, is a 16-byte value pointing to a 24-byte vector in an allocation of its own); charged
// to the budget before parsing.
constexpr uint64_t kJsonTreePerTextByte = 20;

// The folder of a file path ("." for a bare file name).
std::string folder_of(const std::string& path);

}  // namespace candela::io
