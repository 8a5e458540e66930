// `candela bench ...`: hands its arguments to the candela-bench program
// installed beside this one.
#pragma once
#include <string>
#include <vector>

namespace candela::app {

// Replaces this process by candela-bench from the folder of argv0
// (/proc/self/exe first); returns only on failure, with 1 and a message on
// stderr.
int run_bench_program(const char* argv0, const std::vector<std::string>& args);

}  // namespace candela::app
