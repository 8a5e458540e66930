// NumPy arrays: values and a shape in, a .npy file out (format version 1.0: the magic
// "\x93NUMPY", version 1 0, a little-endian uint16 header length, then an ASCII dict
// {'descr': '<f4', 'fortran_order': False, 'shape': (...), } padded with spaces and ended by
// '\n' so that the data starts at a multiple of 64 bytes; then the raw little-endian values in
// C order). Written atomically (io/atomic_write.h).
#include <bit>

#include "io/atomic_write.h"
#include "io/exr_file.h"

namespace candela::io {
namespace {

static_assert(std::endian::native == std::endian::little, "the .npy writer assumes little-endian");

template <class T>
Status write(const std::string& path, const std::vector<T>& values,
             const std::vector<size_t>& shape, const char* descr) {
  size_t count = 1;
  std::string dims;
  for (size_t d : shape) {
    count *= d;
    dims += std::to_string(d) + ",";
  }
  if (shape.size() > 1) dims.pop_back();  // (n,) for one dimension, (a,b) otherwise
  if (shape.empty()) count = 1;
  if (count != values.size())
    return Error{path, 0,
                 "array of " + std::to_string(values.size()) +
                     " values does not match its shape (" + dims + ")"};
  std::string header =
      std::string("{'descr': '") + descr + "', 'fortran_order': False, 'shape': (" + dims + "), }";
  const size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  const uint16_t len = static_cast<uint16_t>(header.size());
  std::string bytes = {'\x93',
                       'N',
                       'U',
                       'M',
                       'P',
                       'Y',
                       1,
                       0,
                       static_cast<char>(len & 0xff),
                       static_cast<char>(len >> 8)};
  bytes += header;
  bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  return write_file_atomically(path, bytes, ".npy");
}

}  // namespace

Status write_npy(const std::string& path, const std::vector<float>& values,
                 const std::vector<size_t>& shape) {
  return write(path, values, shape, "<f4");
}
Status write_npy(const std::string& path, const std::vector<uint32_t>& values,
                 const std::vector<size_t>& shape) {
  return write(path, values, shape, "<u4");
}
Status write_npy(const std::string& path, const std::vector<uint16_t>& values,
                 const std::vector<size_t>& shape) {
  return write(path, values, shape, "<u2");
}

}  // namespace candela::io
