#!/usr/bin/env bash
# Builds candela in the configurations a user or developer may pick, each with -Werror, so none
# of them breaks unnoticed: GCC and Clang, Release (what users build) and Debug. The test build
# (RelWithAsserts) and the sanitizer build (Debug + ASan/UBSan) run the suite in `make test` and
# `make sanitize`; these build the libraries, the CLI and the benchmarks only.
# Usage: scripts/build-matrix.sh [config ...]   configs: gcc-release gcc-debug clang-release clang-debug
set -euo pipefail
cd "$(dirname "$0")/.."
configs=("$@")
[ ${#configs[@]} -gt 0 ] || configs=(gcc-release clang-release)
for c in "${configs[@]}"; do
  case "$c" in
    gcc-*) cc=gcc cxx=g++ ;;
    clang-*) cc=clang cxx=clang++ ;;
    *) echo "build-matrix: unknown config $c" >&2; exit 2 ;;
  esac
  case "$c" in
    *-release) type=Release ;;
    *-debug) type=Debug ;;
    *) echo "build-matrix: unknown config $c" >&2; exit 2 ;;
  esac
  command -v "$cxx" >/dev/null || { echo "build-matrix: $cxx is not installed" >&2; exit 1; }
  dir="build-matrix/$c"
  echo "build-matrix: $c ($cxx, $type)"
  CC=$cc CXX=$cxx cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=$type -DCANDELA_WERROR=ON \
    -DCANDELA_TESTS=OFF >/dev/null
  cmake --build "$dir" -j "$(nproc)"
done
