#!/usr/bin/env bash
# Installs the Debian 12 packages candela builds against, only those that are missing.
# Run as root (or with sudo available). Safe to run again: it does nothing when all are present.
# Usage: install-deps.sh [group ...]; the base group is always installed. Groups:
#   dev   clang and clang-format (the Clang builds and the format check of CI)
#   bench the benchmark's peers (Mesa's OSMesa: llvmpipe; libembree-dev: Embree, optional)
#   fuzz  clang-14 and its runtimes (make fuzz: libFuzzer, ASan, UBSan)
#   cycles Blender, whose Cycles is the GI renderers' reference (bench/cycles_cornell.py; 700 MB)
set -euo pipefail
packages=(cmake ninja-build g++ pkg-config libtbb-dev libstb-dev libtinyobjloader-dev
          nlohmann-json3-dev libcli11-dev libpugixml-dev libgtest-dev libgmock-dev libbenchmark-dev
          libtinygltf-dev libtinyexr-dev zlib1g-dev libhwy-dev python3
          # the Python module (python/) and its tests
          python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
          # rendering across processes (src/distributed, mpirun in the tests); optional
          libopenmpi-dev openmpi-bin)
for group in "$@"; do
  case "$group" in
    dev) packages+=(clang clang-format) ;;
    bench) packages+=(libosmesa6-dev libembree-dev) ;;
    fuzz) packages+=(clang-14 libclang-rt-14-dev) ;;
    cycles) packages+=(blender) ;;
    *) echo "install-deps: unknown group $group" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
