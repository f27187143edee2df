# Benchmarks. Not run by ctest: performance is measured, never asserted (docs/performance.md).
#   build/release/bench/rasterpipe_bench --benchmark_filter=Rasterizer     (Google Benchmark)
#   ninja -C build/release bench-scenes && bench/compare-with-llvmpipe     (rasterpipe vs llvmpipe)
add_executable(rasterpipe_bench bench_pipeline.cpp)
# rasterpipe_oiio_module_code: the textured-floor benchmark decodes its texture in-process.
target_link_libraries(rasterpipe_bench PRIVATE rasterpipe_gltf rasterpipe_scene rasterpipe_pipeline rasterpipe_oiio_module_code
  benchmark::benchmark rasterpipe_warnings)
target_compile_definitions(rasterpipe_bench PRIVATE RASTERPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The comparator: Mesa's llvmpipe timed with `rasterpipe bench`'s frame loop (needs EGL and
# GLES, as the differential tests do).
if(TARGET rasterpipe_gl_reference)
  add_executable(llvmpipe_bench llvmpipe_bench.cpp)
  target_link_libraries(llvmpipe_bench PRIVATE rasterpipe_gl_reference rasterpipe_cli_support rasterpipe_scene
    rasterpipe_image rasterpipe_warnings)
endif()

# The benchmark scenes, generated (never committed: the 1 M-triangle sphere is 24 MB) into
# BUILD/bench/bench-scenes by `ninja bench-scenes`; not part of the default build.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_FOUND)
  set(bench_scene_dir ${CMAKE_CURRENT_BINARY_DIR}/bench-scenes)
  set(bench_scenes)
  foreach(name sphere-100k sphere-1m textured-floor overdraw-64 clip-grid)
    list(APPEND bench_scenes ${bench_scene_dir}/${name}.glb)
  endforeach()
  add_custom_command(OUTPUT ${bench_scenes}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make-bench-scenes ${bench_scene_dir}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make-bench-scenes ${PROJECT_SOURCE_DIR}/tools/gltf_builder.py
    COMMENT "Generating the benchmark scenes in ${bench_scene_dir}")
  add_custom_target(bench-scenes DEPENDS ${bench_scenes})
endif()
