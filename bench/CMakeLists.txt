# candela-bench: the whole-frame benchmarks (`candela bench` runs it); bench_stages: the Google
# Benchmark micro-benchmarks of single stages. Embree 3 (optional) is the ray tracer's peer:
# embree_peer.cpp when CMake finds it, embree_absent.cpp otherwise.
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
set(CANDELA_LAYERS "${CANDELA_LAYERS}bench raster light io render\nbench/stages raster io draw2d\n" PARENT_SCOPE)
