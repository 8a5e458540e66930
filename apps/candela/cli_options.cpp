// Option helpers (see cli_options.h).
#include "cli_options.h"

#include <cmath>
#include <cstdio>

namespace candela::app {

std::string join_names(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? separator : "") + names[i];
  return out;
}

namespace {

std::string number_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

CLI::Option* add_number(CLI::App& app, const std::string& flags, double lo, double hi, bool lo_open,
                        bool integer, const std::string& help, std::function<void(double)> set) {
  const std::string name = flags.substr(flags.rfind(',') + 1);
  // Unbounded above (hi >= 1e29): "greater than 0", "at least 0".
  const std::string range =
      hi >= 1e29 ? (lo_open ? "greater than " : "at least ") + number_text(lo)
                 : (lo_open ? "more than " : "") + number_text(lo) + " to " + number_text(hi);
  CLI::Option* opt = app.add_option_function<std::string>(
      flags,
      [=](const std::string& v) {
        size_t used = 0;
        double x = 0;
        try {
          x = std::stod(v, &used);
        } catch (...) {
          used = 0;
        }
        if (used != v.size() || used == 0 || !std::isfinite(x) || (integer && x != std::floor(x)))
          throw CLI::ValidationError(name, std::string("expected ") +
                                               (integer ? "a whole number" : "a number") +
                                               " from " + range + ", got \"" + v + "\"");
        if (x < lo || x > hi || (lo_open && x == lo))
          throw CLI::ValidationError(name, "expected " + range + ", got " + v);
        set(x);
      },
      help + " (" + range + ")");
  opt->type_name(integer ? "INT" : "NUMBER");
  return opt;
}

double parse_seconds(const std::string& t) {
  size_t pos = 0;
  double v = -1;
  try {
    v = std::stod(t, &pos);
  } catch (...) {
    return -1;
  }
  const std::string unit = t.substr(pos);
  if (unit.empty() || unit == "s") return v;
  if (unit == "ms") return v / 1e3;
  if (unit == "m" || unit == "min") return v * 60;
  if (unit == "h") return v * 3600;
  return -1;
}

}  // namespace candela::app
