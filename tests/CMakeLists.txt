find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per library; tests/<lib>/*.cpp mirror src/<lib>/.
set(CANDELA_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data")
set(CANDELA_EXAMPLES "${CMAKE_SOURCE_DIR}/examples")
set(CANDELA_LAYERS_TESTS "")
function(candela_test lib)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${lib} ${srcs})
  target_include_directories(test_${lib} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${lib} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(test_${lib} PRIVATE
    CANDELA_SHARED_DATA="${CANDELA_SHARED_DATA}"
    CANDELA_EXAMPLES="${CANDELA_EXAMPLES}"
    CANDELA_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    CANDELA_BINARY="$<TARGET_FILE:candela_cli>")
  gtest_discover_tests(test_${lib} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  set(deps "")
  foreach(d IN LISTS ARGN)
    if(d MATCHES "^candela_(.*)$")
      list(APPEND deps ${CMAKE_MATCH_1})
    endif()
  endforeach()
  string(REPLACE ";" " " deps "${deps}")
  set(CANDELA_LAYERS_TESTS "${CANDELA_LAYERS_TESTS}tests/${lib} ${deps}\n" PARENT_SCOPE)
endfunction()

candela_test(core candela_core)
candela_test(simd candela_simd)
candela_test(scene candela_scene)
candela_test(shading candela_shading)
candela_test(color candela_color)
candela_test(draw2d candela_draw2d candela_raster)
candela_test(raster candela_raster)
# trace: raster and light are oracles of the texture and metal-roughness agreement tests.
candela_test(trace candela_trace candela_io candela_raster candela_light)
candela_test(light candela_light candela_io)
candela_test(io candela_io candela_raster candela_light)
candela_test(cli candela_io candela_raster)
# The fuzz targets' entry points and their regression inputs (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)
set(CANDELA_LAYERS_TESTS "${CANDELA_LAYERS_TESTS}tests/fuzz io draw2d\n")
# render: the public API (linked as objects, so the internals are at hand as oracles).
candela_test(render candela_render candela_raster candela_light candela_io)
candela_test(parallel candela_parallel)
# The installed-package test's consumer program sees the public headers only.
set(CANDELA_LAYERS "${CANDELA_LAYERS}${CANDELA_LAYERS_TESTS}tests/install @public\n" PARENT_SCOPE)

# The layering: no file includes a header of a library its target does not link.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME Layers.EveryIncludeIsOfALinkedLibrary
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py
                 ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/layers.txt)

# Rendering across processes under mpirun (tests/distributed): skipped (status 77) when candela
# is built without MPI.
set(candela_mpirun none)
if(CANDELA_MPI AND CANDELA_MPIEXEC)
  set(candela_mpirun ${CANDELA_MPIEXEC})
endif()
foreach(mode views tiles data faults)
  add_test(NAME Distributed.${mode}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/distributed/check_distributed.py
                   $<TARGET_FILE:candela_cli> ${candela_mpirun} ${CMAKE_SOURCE_DIR}/examples ${mode})
  set_tests_properties(Distributed.${mode} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                       RUN_SERIAL TRUE)
endforeach()

# The installed package: cmake --install into a temporary prefix, a program built against it
# (CMake and pkg-config), the installed CLI and Python module, no build-machine paths. Not in
# the sanitizer build: the consumer program and Python are built without the ASan runtime.
if(NOT CANDELA_SANITIZE)
  add_test(NAME Install.APackageOutsideTheTreeBuildsAndRenders
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.py
                   ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(Install.APackageOutsideTheTreeBuildsAndRenders PROPERTIES TIMEOUT 600)
endif()
