// Writing an output file so that it is never seen half-written: the bytes go to a new temporary
// file in the same folder (so the rename cannot cross file systems), which is flushed to disk
// and then renamed over the destination (POSIX rename is atomic). An interrupted or failed
// write leaves the previous file, or none, and removes its temporary. Every writer of io/ (PNG,
// 16-bit PNG, EXR, .npy, .hdr, saved radiosity) ends here.
#pragma once
#include <string>
#include <string_view>

#include "core/result.h"

namespace candela::io {

// `what` names the kind of file in errors ("PNG"); the Error names `path`.
Status write_file_atomically(const std::string& path, std::string_view bytes,
                             const std::string& what);

}  // namespace candela::io
