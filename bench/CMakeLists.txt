# candela-bench: the whole-frame benchmarks (`candela bench` runs it); bench_stages: the Google
# Benchmark micro-benchmarks of single stages; candela-llvmpipe: the llvmpipe peer of the
# rasterizer benchmarks (`candela bench --vs-llvmpipe`), built only when Mesa's OSMesa is found.
# Embree 3 (optional) is the ray tracer's peer: embree_peer.cpp when CMake finds it,
# embree_absent.cpp otherwise.
find_package(benchmark REQUIRED)
find_package(embree 3.13 QUIET)
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(embree_FOUND)
  list(FILTER bench_srcs EXCLUDE REGEX "embree_absent\\.cpp$")
else()
  list(FILTER bench_srcs EXCLUDE REGEX "embree_peer\\.cpp$")
endif()
add_executable(candela-bench ${bench_srcs})
target_link_libraries(candela-bench PRIVATE candela_raster candela_light candela_io candela_render
                                            CLI11::CLI11)
install(TARGETS candela-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})  # `candela bench` runs it
if(embree_FOUND)
  target_link_libraries(candela-bench PRIVATE embree)
endif()
file(GLOB stage_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stages/*.cpp)
add_executable(bench_stages ${stage_srcs})
target_link_libraries(bench_stages PRIVATE candela_raster candela_io benchmark::benchmark_main)
# GLU's tessellator (libglu1-mesa-dev), the peer of the tessellator benchmarks, when installed.
find_path(GLU_INCLUDE_DIR GL/glu.h)
find_library(GLU_LIBRARY GLU)
if(GLU_INCLUDE_DIR AND GLU_LIBRARY)
  target_include_directories(bench_stages PRIVATE ${GLU_INCLUDE_DIR})
  target_link_libraries(bench_stages PRIVATE ${GLU_LIBRARY})
  target_compile_definitions(bench_stages PRIVATE CANDELA_HAVE_GLU)
else()
  message(STATUS "GLU not found: the tessellator benchmarks run without their GLU peer")
endif()
# find_path/find_library search again while not found, so installing OSMesa later (make bench)
# is picked up by the next configure of the same build folder.
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(OSMESA_LIBRARY OSMesa)
if(OSMESA_INCLUDE_DIR AND OSMESA_LIBRARY)
  add_executable(candela-llvmpipe llvmpipe/llvmpipe_runner.cpp raster_workloads.cpp)
  target_include_directories(candela-llvmpipe PRIVATE ${OSMESA_INCLUDE_DIR})
  target_link_libraries(candela-llvmpipe PRIVATE candela_io ${OSMESA_LIBRARY} CLI11::CLI11)
  add_dependencies(candela-bench candela-llvmpipe)
else()
  message(STATUS "OSMesa not found: candela-llvmpipe (bench --vs-llvmpipe) is not built")
endif()
set(CANDELA_LAYERS "${CANDELA_LAYERS}bench raster light io render\nbench/stages raster io draw2d\nbench/llvmpipe io\n" PARENT_SCOPE)
