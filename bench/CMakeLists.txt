# candela-bench: the whole-frame benchmarks (`candela bench` runs it); bench_stages: the Google
# Benchmark micro-benchmarks of single stages.
find_package(benchmark REQUIRED)
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(candela-bench ${bench_srcs})
target_link_libraries(candela-bench PRIVATE candela_raster candela_light candela_io candela_render
                                            CLI11::CLI11)
install(TARGETS candela-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})  # `candela bench` runs it
file(GLOB stage_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stages/*.cpp)
add_executable(bench_stages ${stage_srcs})
target_link_libraries(bench_stages PRIVATE candela_raster candela_io benchmark::benchmark_main)
set(CANDELA_LAYERS "${CANDELA_LAYERS}bench raster light io render\nbench/stages raster io draw2d\n" PARENT_SCOPE)
