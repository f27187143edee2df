# Fuzz targets. The replay drivers are always built and run the committed corpus under
# ctest (label "fuzz"); the libFuzzer binaries need clang:
#   cmake -S . -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ -DRASTERPIPE_BUILD_FUZZERS=ON
#   build/fuzz/fuzz/fuzz_json_scene fuzz/corpus/json_scene -max_total_time=60
file(GLOB json_scene_corpus CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/json_scene/*)
add_executable(replay_json_scene replay_main.cpp fuzz_json_scene.cpp)
target_link_libraries(replay_json_scene PRIVATE rasterpipe_scene rasterpipe_pipeline rasterpipe_warnings)
if(RASTERPIPE_BUILD_TESTS)
  add_test(NAME fuzz.json_scene_corpus COMMAND replay_json_scene ${json_scene_corpus})
  set_tests_properties(fuzz.json_scene_corpus PROPERTIES LABELS fuzz)
endif()

if(RASTERPIPE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RASTERPIPE_BUILD_FUZZERS needs clang (libFuzzer)")
  endif()
  add_executable(fuzz_json_scene fuzz_json_scene.cpp)
  target_link_options(fuzz_json_scene PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_json_scene PRIVATE rasterpipe_scene rasterpipe_pipeline)
endif()
