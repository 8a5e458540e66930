cmake_minimum_required(VERSION 3.22)
project(candela VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CANDELA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CANDELA_BENCH "Build the benchmarks (candela-bench, bench_stages)" ON)
option(CANDELA_TESTS "Build the test suite" ON)
# Warnings are errors only where someone asked for it (CI, developers): a user's newer compiler
# may warn about things ours does not, and that must never break their build.
option(CANDELA_WERROR "Treat compiler warnings as errors" OFF)

# Release with assertions: optimised, asserts kept (the test build).
set(CMAKE_CXX_FLAGS_RELWITHASSERTS "-O2 -g1" CACHE STRING "" FORCE)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithAsserts)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CANDELA_WERROR)
  add_compile_options(-Werror)
endif()
if(CANDELA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(TBB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(pugixml REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# glTF (libtinygltf: a shared library built against the system stb and nlohmann json), float EXR
# (libtinyexr, shared) and zlib (the 16-bit PNG writer); used by io/ only.
find_package(TinyGLTF REQUIRED)
find_package(tinyexr REQUIRED)
find_package(ZLIB REQUIRED)
# SIMD with runtime dispatch (src/simd): Google Highway.
find_package(hwy REQUIRED)

# Each folder of src/ is one library (docs/architecture.md, "Layers"); the link graph is the
# layering, and tests/check_includes.py fails when a file includes a header of a library its
# target does not link. The graph is written to layers.txt for that check.
set(CANDELA_LAYERS "")
function(candela_library name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(candela_${name} STATIC ${srcs})
  target_include_directories(candela_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(candela_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set(deps "")
  foreach(d IN LISTS ARG_DEPS ARG_PRIVATE_DEPS)
    if(d MATCHES "^candela_(.*)$")
      list(APPEND deps ${CMAKE_MATCH_1})
    endif()
  endforeach()
  string(REPLACE ";" " " deps "${deps}")
  set(CANDELA_LAYERS "${CANDELA_LAYERS}src/${name} ${deps}\n" PARENT_SCOPE)
endfunction()

candela_library(core)
candela_library(simd DEPS candela_core hwy::hwy)
candela_library(parallel DEPS candela_core TBB::tbb)
candela_library(scene DEPS candela_core)
candela_library(shading DEPS candela_scene)
candela_library(color DEPS candela_core)
candela_library(draw2d DEPS candela_scene candela_color)
candela_library(raster DEPS candela_shading candela_color candela_parallel candela_draw2d)
candela_library(trace DEPS candela_shading candela_color candela_parallel)
candela_library(light DEPS candela_trace candela_raster)
candela_library(io DEPS candela_scene candela_color
                PRIVATE_DEPS nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader PkgConfig::STB
                             pugixml::pugixml TinyGLTF::TinyGLTF tinyexr::tinyexr ZLIB::ZLIB)

file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/candela/*.cpp)
add_executable(candela ${app_srcs})
target_link_libraries(candela PRIVATE candela_raster candela_light candela_io CLI11::CLI11)
set(CANDELA_LAYERS "${CANDELA_LAYERS}apps/candela raster light io draw2d\n")

if(CANDELA_BENCH)
  add_subdirectory(bench)
endif()
if(CANDELA_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
file(WRITE ${CMAKE_BINARY_DIR}/layers.txt "${CANDELA_LAYERS}")
