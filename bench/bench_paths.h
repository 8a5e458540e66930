// Where the benchmarks find their inputs, with no build-machine paths compiled in.
#pragma once
#include <initializer_list>
#include <string>

namespace candela::bench {

// $env_var when set; else the first of `relative` that is a folder, tried against the working
// directory and then against this program's folder and each of its parents. Empty when none.
std::string find_folder(const char* env_var, std::initializer_list<const char*> relative,
                        const char* argv0);

}  // namespace candela::bench
