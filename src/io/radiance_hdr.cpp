// Strict Radiance RGBE decoder (see radiance_hdr.h).
#include "io/radiance_hdr.h"

#include <cmath>

namespace candela::io {
namespace {

struct Reader {
  std::string_view bytes;
  size_t at = 0;
  bool line(std::string_view& out) {  // up to '\n', which is consumed
    const size_t end = bytes.find('\n', at);
    if (end == std::string_view::npos) return false;
    out = bytes.substr(at, end - at);
    at = end + 1;
    return true;
  }
  size_t left() const { return bytes.size() - at; }
};

// "-Y 512 +X 1024" -> (512, 1024); false for anything else.
bool parse_resolution(std::string_view s, long& h, long& w) {
  const auto number = [&](size_t& i, long& v) {
    v = 0;
    size_t digits = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9' && digits < 9)
      v = v * 10 + (s[i++] - '0'), ++digits;
    return digits > 0 && (i == s.size() || s[i] < '0' || s[i] > '9');
  };
  const auto skip = [&](size_t& i) {
    while (i < s.size() && s[i] == ' ') ++i;
  };
  size_t i = 0;
  if (s.substr(0, 2) != "-Y") return false;
  i = 2;
  skip(i);
  if (!number(i, h)) return false;
  skip(i);
  if (s.substr(i, 2) != "+X") return false;
  i += 2;
  skip(i);
  if (!number(i, w)) return false;
  skip(i);
  return i == s.size();
}

Color rgbe_to_color(const unsigned char* p) {
  if (p[3] == 0) return {0, 0, 0};
  const float f = static_cast<float>(std::ldexp(1.0f, p[3] - (128 + 8)));  // as stb_image
  return {p[0] * f, p[1] * f, p[2] * f};
}

}  // namespace

bool is_radiance_hdr(std::string_view bytes) {
  return bytes.substr(0, 11) == "#?RADIANCE\n" || bytes.substr(0, 7) == "#?RGBE\n";
}

Result<HdrImage> decode_radiance_hdr(std::string_view bytes, const std::string& name,
                                     Budget& budget) {
  if (!is_radiance_hdr(bytes)) return Error{name, 0, "not a Radiance .hdr file (no #?RADIANCE)"};
  Reader r{bytes};
  std::string_view line;
  r.line(line);  // the signature
  bool rgbe = false;
  int line_no = 1;
  for (;;) {
    if (!r.line(line)) return Error{name, line_no, "truncated header (no empty line ends it)"};
    ++line_no;
    if (line.empty()) break;
    if (line == "FORMAT=32-bit_rle_rgbe") rgbe = true;
    if (line.substr(0, 7) == "FORMAT=" && !rgbe)
      return Error{name, line_no,
                   "unsupported " + std::string(line) + " (only 32-bit_rle_rgbe is read)"};
  }
  if (!rgbe) return Error{name, 0, "no FORMAT=32-bit_rle_rgbe line in the header"};
  long h = 0, w = 0;
  if (!r.line(line) || !parse_resolution(line, h, w))
    return Error{name, line_no + 1,
                 "expected the resolution \"-Y height +X width\", got \"" +
                     std::string(line.substr(0, 40)) + "\""};
  if (w < 1 || h < 1 || w > kMaxEnvironmentWidth || h > kMaxEnvironmentHeight)
    return Error{name, line_no + 1,
                 "the header declares " + std::to_string(w) + "x" + std::to_string(h) +
                     " (at most " + std::to_string(kMaxEnvironmentWidth) + "x" +
                     std::to_string(kMaxEnvironmentHeight) + ")"};
  const size_t width = size_t(w), height = size_t(h);
  // The least a scanline can take: 4 bytes a pixel flat; run-length: its 4-byte header and, per
  // channel, one 2-byte run per 127 pixels.
  const bool rle_possible = width >= 8 && width < 32768;
  const size_t min_row = rle_possible ? 4 + 4 * 2 * ((width + 126) / 127) : 4 * width;
  if (r.left() / height < min_row)
    return Error{name, 0,
                 "truncated: " + std::to_string(r.left()) + " bytes of pixel data cannot hold " +
                     std::to_string(w) + "x" + std::to_string(h) + " pixels (the header lies?)"};
  if (auto ok = budget.charge(uint64_t(width) * height * sizeof(Color), name, "environment map");
      !ok)
    return ok.error();
  HdrImage img;
  img.width = int(w), img.height = int(h);
  img.texels.resize(width * height);
  const auto truncated = [&](size_t row) {
    return Error{name, 0,
                 "truncated: scanline " + std::to_string(row) + " of " + std::to_string(h) +
                     " is incomplete"};
  };
  const unsigned char* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const auto flat_rows = [&](size_t from) -> Status {
    if (r.left() < (height - from) * width * 4) return truncated(from + r.left() / (width * 4));
    for (size_t i = from * width; i < width * height; ++i, r.at += 4)
      img.texels[i] = rgbe_to_color(p + r.at);
    return {};
  };
  const bool rle =
      rle_possible && r.left() >= 4 && p[r.at] == 2 && p[r.at + 1] == 2 && !(p[r.at + 2] & 0x80);
  if (!rle) {
    if (auto ok = flat_rows(0); !ok) return ok.error();
    return img;
  }
  std::vector<unsigned char> row(width * 4);
  for (size_t y = 0; y < height; ++y) {
    if (r.left() < 4) return truncated(y);
    const unsigned char* q = p + r.at;
    if (q[0] != 2 || q[1] != 2 || (q[2] & 0x80) || ((size_t(q[2]) << 8) | q[3]) != width)
      return Error{name, 0,
                   "scanline " + std::to_string(y) +
                       ": bad run-length header (mixed flat and run-length rows?)"};
    r.at += 4;
    for (size_t k = 0; k < 4; ++k) {
      for (size_t x = 0; x < width;) {
        if (r.left() < 1) return truncated(y);
        size_t count = p[r.at++];
        const bool run = count > 128;
        if (run) count -= 128;
        if (count == 0 || count > width - x)
          return Error{name, 0,
                       "scanline " + std::to_string(y) + ": run of " + std::to_string(count) +
                           " overruns the row of " + std::to_string(w) + " pixels"};
        if (r.left() < (run ? 1 : count)) return truncated(y);
        for (size_t z = 0; z < count; ++z) row[(x + z) * 4 + k] = p[r.at + (run ? 0 : z)];
        r.at += run ? 1 : count;
        x += count;
      }
    }
    for (size_t x = 0; x < width; ++x) img.texels[y * width + x] = rgbe_to_color(&row[x * 4]);
  }
  return img;
}

}  // namespace candela::io
