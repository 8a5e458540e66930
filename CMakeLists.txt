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
# The binaries name their sources relative to the tree (assert messages, debug info), so nothing
# built holds a path of the machine it was built on.
add_compile_options(-ffile-prefix-map=${CMAKE_SOURCE_DIR}=. -ffile-prefix-map=${CMAKE_BINARY_DIR}=build)
# The libraries go into libcandela.so (the public API, include/candela): position-independent,
# and hidden unless the API exports them (CANDELA_API).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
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
# Python: Debian's python3 (with python3-numpy and python3-pybind11) unless
# -DPython3_EXECUTABLE names another; the layering check, the module and its tests use it.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()

# Each folder of src/ is one library (docs/architecture.md, "Layers"); the link graph is the
# layering, and tests/check_includes.py fails when a file includes a header of a library its
# target does not link. The graph is written to layers.txt for that check.
set(CANDELA_LAYERS "")
# PUBLIC_CLIENT: a library built on the public API only (<candela/...>, like the CLI).
function(candela_library name)
  cmake_parse_arguments(ARG "PUBLIC_CLIENT" "" "DEPS;PRIVATE_DEPS" ${ARGN})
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
  if(ARG_PUBLIC_CLIENT)
    set(deps "@public")
  endif()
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
candela_library(trace DEPS candela_shading candela_color candela_parallel candela_simd)
# Bit-identical hits on every SIMD target: no multiply-add the source does not ask for.
target_compile_options(candela_trace PUBLIC -ffp-contract=off)
candela_library(light DEPS candela_trace candela_raster)
candela_library(io DEPS candela_scene candela_color
                PRIVATE_DEPS nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader PkgConfig::STB
                             pugixml::pugixml TinyGLTF::TinyGLTF tinyexr::tinyexr ZLIB::ZLIB)

# The public API (include/candela, implemented in src/render): compiled once as objects, linked
# into libcandela.so (candela::candela, what users and the CLI link) and into the Python module.
# The internal libraries are private to it: a client's include path holds include/ only.
include(GNUInstallDirs)
configure_file(${CMAKE_SOURCE_DIR}/include/candela/version.h.in
               ${CMAKE_BINARY_DIR}/include/candela/version.h @ONLY)
file(GLOB render_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/render/*.cpp)
add_library(candela_render OBJECT ${render_srcs})
target_include_directories(candela_render
  PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>
  PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(candela_render PRIVATE candela_light candela_io candela_draw2d)
set(CANDELA_LAYERS "${CANDELA_LAYERS}src/render light io draw2d\n")
add_library(candela SHARED $<TARGET_OBJECTS:candela_render>)
add_library(candela::candela ALIAS candela)
target_include_directories(candela PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(candela PUBLIC cxx_std_20)
target_link_libraries(candela PRIVATE candela_light candela_io candela_draw2d)
set_target_properties(candela PROPERTIES VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# The CLI: a client of the public API only (the layering check and its include path hold it
# to <candela/...>).
file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/candela/*.cpp)
add_executable(candela_cli ${app_srcs})
set_target_properties(candela_cli PROPERTIES OUTPUT_NAME candela
                      INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(candela_cli PRIVATE candela::candela CLI11::CLI11)

# Rendering across processes with MPI (src/distributed, docs/distributed.md): optional, on when
# an MPI is found (Debian: libopenmpi-dev); a client of the public API, linked by the CLI.
find_package(MPI COMPONENTS CXX QUIET)
option(CANDELA_MPI "Render across processes with MPI (mpirun candela render ...)" ${MPI_CXX_FOUND})
if(CANDELA_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "CANDELA_MPI is on but no MPI was found (Debian: libopenmpi-dev)")
  endif()
  find_package(Threads REQUIRED)
  candela_library(distributed PUBLIC_CLIENT DEPS candela::candela MPI::MPI_CXX Threads::Threads)
  target_link_libraries(candela_cli PRIVATE candela_distributed)
  target_compile_definitions(candela_cli PRIVATE CANDELA_HAVE_MPI=1)
  find_program(CANDELA_MPIEXEC NAMES mpirun mpiexec)
else()
  # Not built, but its files stay held to the public API by the layering check.
  set(CANDELA_LAYERS "${CANDELA_LAYERS}src/distributed @public\n")
endif()
set(CANDELA_LAYERS "${CANDELA_LAYERS}apps/candela @public\ninclude/candela @public\n")

include(cmake/install.cmake)

if(CANDELA_BENCH)
  add_subdirectory(bench)
endif()
if(CANDELA_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The Python module (python/), after the tests so that its pytest run is one of them.
option(CANDELA_PYTHON "Build the Python module (pybind11)" ON)
if(CANDELA_PYTHON)
  add_subdirectory(python)
endif()

file(WRITE ${CMAKE_BINARY_DIR}/layers.txt "${CANDELA_LAYERS}")
