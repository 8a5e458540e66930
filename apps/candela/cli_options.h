// Option helpers shared by the subcommands: enum options that list their
// choices in --help as "flat|gouraud|phong|unlit" and answer a wrong value with
// the choices ("--shading: expected one of flat, gouraud, phong, unlit, got
// \"smooth\""), and value parsers (durations, x,y pairs).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace candela::app {

template <class T>
struct Choice {
  const char* name;
  T value;
  bool listed = true;  // false: an accepted alias not shown in --help
};

std::string join_names(const std::vector<std::string>& names, const char* separator);

// Adds `flags` (e.g. "--shading") setting target to the chosen value; the
// default shown in --help is default_name ("" for none).
template <class T>
CLI::Option* add_enum(CLI::App& app, const std::string& flags, T& target,
                      std::vector<Choice<T>> choices, const std::string& help,
                      const std::string& default_name = "") {
  std::vector<std::string> listed;
  for (const Choice<T>& c : choices)
    if (c.listed) listed.push_back(c.name);
  const std::string name = flags.substr(flags.rfind(',') + 1);
  CLI::Option* opt = app.add_option_function<std::string>(
      flags,
      [&target, choices, listed, name](const std::string& v) {
        for (const Choice<T>& c : choices)
          if (v == c.name) {
            target = c.value;
            return;
          }
        throw CLI::ValidationError(
            name, "expected one of " + join_names(listed, ", ") + ", got \"" + v + "\"");
      },
      help + (default_name.empty() ? "" : " (default " + default_name + ")"));
  opt->type_name(join_names(listed, "|"));
  return opt;
}

// "30s", "2m", "500ms", "1h" or plain seconds; negative when unreadable.
double parse_seconds(const std::string& text);

// A number option in [lo, hi] (lo_open: lo itself excluded) whose range error reads
// "--width: expected 1 to 16384, got 0"; --help shows the range.
CLI::Option* add_number(CLI::App& app, const std::string& flags, double lo, double hi, bool lo_open,
                        bool integer, const std::string& help, std::function<void(double)> set);

template <class T>
CLI::Option* add_int(CLI::App& app, const std::string& flags, T& target, long long lo, long long hi,
                     const std::string& help) {
  return add_number(app, flags, double(lo), double(hi), false, true, help,
                    [&target](double v) { target = static_cast<T>(v); });
}

template <class T>
CLI::Option* add_float(CLI::App& app, const std::string& flags, T& target, double lo, double hi,
                       const std::string& help, bool lo_open = false) {
  return add_number(app, flags, lo, hi, lo_open, false, help,
                    [&target](double v) { target = static_cast<T>(v); });
}

}  // namespace candela::app
