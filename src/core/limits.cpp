// The memory budget and byte counts in text (see limits.h).
#include "core/limits.h"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace candela {

Status Budget::charge(uint64_t bytes, const std::string& file, const std::string& what) {
  const uint64_t total = saturating_add(used_, bytes);
  if (total > limits_.max_memory_bytes)
    return Error{file, 0,
                 what + " needs " + format_bytes(bytes) + ", over the memory budget of " +
                     format_bytes(limits_.max_memory_bytes) +
                     (used_ ? " (" + format_bytes(used_) + " already in use)" : std::string()) +
                     " (--max-memory raises it)",
                 true};
  used_ = total;
  return {};
}

std::string format_bytes(uint64_t bytes) {
  if (bytes == UINT64_MAX) return "more than 16 EiB";
  const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  if (bytes < kKiB) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
  double v = double(bytes) / double(kKiB);
  int u = 0;
  while (v >= 1024 && u < 5) v /= 1024, ++u;
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 10 ? "%.1f %s" : "%.0f %s", v, units[u]);
  return buf;
}

std::optional<uint64_t> parse_bytes(const std::string& text) {
  size_t i = 0;
  double v = 0;
  bool digits = false;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])))
    v = v * 10 + (text[i++] - '0'), digits = true;
  if (i < text.size() && text[i] == '.') {
    double scale = 0.1;
    for (++i; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i)
      v += (text[i] - '0') * scale, scale /= 10, digits = true;
  }
  if (!digits) return std::nullopt;
  std::string unit = text.substr(i);
  for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (unit.size() > 1 && (unit.back() == 'b')) unit.pop_back();  // 4GB, 4GiB -> 4G(i)
  if (unit.size() > 1 && unit.back() == 'i') unit.pop_back();    // binary either way
  double k = 1;
  if (unit == "k")
    k = double(kKiB);
  else if (unit == "m")
    k = double(kMiB);
  else if (unit == "g")
    k = double(kGiB);
  else if (unit == "t")
    k = double(kGiB) * 1024;
  else if (!unit.empty() && unit != "b")
    return std::nullopt;
  const double bytes = v * k;
  if (!(bytes >= 1) || bytes >= 1.8e19) return std::nullopt;
  return static_cast<uint64_t>(bytes);
}

}  // namespace candela
