# The fuzz targets (docs/robustness.md), one file each: fuzz_<name>.cpp defines libFuzzer's
# LLVMFuzzerTestOneInput for one parser.
# - CANDELA_FUZZ=ON (clang only; the libraries are then compiled with
#   -fsanitize=fuzzer-no-link,address,undefined): one libFuzzer program per target, all built by
#   the `fuzzers` target and run by tests/fuzz/run_fuzzers.sh (make fuzz, .ci/run).
# - Otherwise (the test suite): one program, fuzz_replay, with every target's entry point, so that
#   GCC compiles them too and the suite replays tests/fuzz/regressions/<name>/ through them.
set(CANDELA_FUZZERS scene_json obj gltf glb svg views radiosity hdr exr texture)
if(CANDELA_FUZZ)
  add_custom_target(fuzzers)
  foreach(name IN LISTS CANDELA_FUZZERS)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE candela_io candela_draw2d)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers fuzz_${name})
  endforeach()
  return()
endif()

set(replay_srcs replay_main.cpp)
foreach(name IN LISTS CANDELA_FUZZERS)
  list(APPEND replay_srcs fuzz_${name}.cpp)
  set_source_files_properties(fuzz_${name}.cpp PROPERTIES
    COMPILE_DEFINITIONS "LLVMFuzzerTestOneInput=fuzz_${name}_one_input")
endforeach()
add_executable(fuzz_replay ${replay_srcs})
target_link_libraries(fuzz_replay PRIVATE candela_io candela_draw2d)
foreach(name IN LISTS CANDELA_FUZZERS)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    add_test(NAME Fuzz.Regressions.${name}
             COMMAND fuzz_replay ${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
endforeach()
