# Fuzz targets (docs/reliability.md, "Fuzzing"). Each target is one LLVMFuzzerTestOneInput in
# fuzz_<name>.cpp, built two ways:
# - always, as replay_<name> (replay_main.cpp), which ctest runs (label "fuzz") over the seed
#   corpus fuzz/corpus/<name>/ and the inputs that once crashed, fuzz/regressions/<name>/;
# - with clang's libFuzzer when RASTERPIPE_BUILD_FUZZERS=ON, as fuzz_<name>:
#     CC=clang CXX=clang++ cmake -S . -B build/fuzz -DRASTERPIPE_BUILD_FUZZERS=ON
#     build/fuzz/fuzz/fuzz_gltf -max_total_time=60 NEW_DIR fuzz/corpus/gltf
#   (tools/fuzz runs every target for a time from its seeds, as CI does).
function(rasterpipe_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  file(GLOB corpus CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*)
  file(GLOB regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  add_executable(replay_${name} replay_main.cpp fuzz_${name}.cpp ${ARG_SOURCES})
  target_include_directories(replay_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(replay_${name} PRIVATE ${ARG_LIBS} rasterpipe_warnings)
  if(RASTERPIPE_BUILD_TESTS)
    add_test(NAME fuzz.${name}_corpus COMMAND replay_${name} ${corpus})
    set_tests_properties(fuzz.${name}_corpus PROPERTIES LABELS fuzz)
    if(regressions)
      add_test(NAME fuzz.${name}_regressions COMMAND replay_${name} ${regressions})
      set_tests_properties(fuzz.${name}_regressions PROPERTIES LABELS fuzz)
    endif()
  endif()
  if(RASTERPIPE_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "RASTERPIPE_BUILD_FUZZERS needs clang (libFuzzer)")
    endif()
    add_executable(fuzz_${name} fuzz_${name}.cpp ${ARG_SOURCES})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS} rasterpipe_warnings)
  endif()
endfunction()

rasterpipe_add_fuzz_target(json_scene LIBS rasterpipe_scene rasterpipe_pipeline)
rasterpipe_add_fuzz_target(gltf LIBS rasterpipe_scene rasterpipe_gltf rasterpipe_pipeline rasterpipe_oiio_module_code)
rasterpipe_add_fuzz_target(geometry LIBS rasterpipe_pipeline)
rasterpipe_add_fuzz_target(orient_batch
  SOURCES ${PROJECT_SOURCE_DIR}/src/cli/command_orient.cpp
  LIBS rasterpipe_orientation rasterpipe_io nlohmann_json::nlohmann_json rasterpipe_cli_support)
rasterpipe_add_fuzz_target(compare LIBS rasterpipe_compare)
