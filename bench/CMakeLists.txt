# candela-bench: the whole-frame benchmarks (`candela bench` runs it); bench_stages: the Google
# Benchmark micro-benchmarks of single stages; candela-llvmpipe: the llvmpipe peer of the
# rasterizer benchmarks (`candela bench --vs-llvmpipe`), built only when Mesa's OSMesa is found.
find_package(benchmark REQUIRED)
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(candela-bench ${bench_srcs})
target_link_libraries(candela-bench PRIVATE candela_raster candela_light candela_io candela_render
                                            CLI11::CLI11)
install(TARGETS candela-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})  # `candela bench` runs it
file(GLOB stage_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stages/*.cpp)
add_executable(bench_stages ${stage_srcs})
target_link_libraries(bench_stages PRIVATE candela_raster candela_io benchmark::benchmark_main)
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
