// NumPy arrays: values and a shape in, a .npy file out (format version 1.0: the magic
// "\x93NUMPY", version 1 0, a little-endian uint16 header length, then an ASCII dict
// {'descr': '<f4', 'fortran_order': False, 'shape': (...), } padded with spaces and ended by
// '\n' so that the data starts at a multiple of 64 bytes; then the raw little-endian values in
// C order).
#include <bit>
#include <cstdio>
#include <memory>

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
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f) return Error{path, 0, "cannot open for writing"};
  const uint16_t len = static_cast<uint16_t>(header.size());
  const unsigned char magic[8] = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0};
  bool ok = std::fwrite(magic, 1, 8, f.get()) == 8;
  const unsigned char len_le[2] = {static_cast<unsigned char>(len & 0xff),
                                   static_cast<unsigned char>(len >> 8)};
  ok = ok && std::fwrite(len_le, 1, 2, f.get()) == 2;
  ok = ok && std::fwrite(header.data(), 1, header.size(), f.get()) == header.size();
  ok = ok && (values.empty() ||
              std::fwrite(values.data(), sizeof(T), values.size(), f.get()) == values.size());
  if (std::fclose(f.release()) != 0) ok = false;
  if (!ok) return Error{path, 0, "cannot write .npy (disk full?)"};
  return {};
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
