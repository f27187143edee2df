# Benchmarks (Google Benchmark). Not run by ctest: performance is measured, never asserted.
#   build/release/bench/rasterpipe_bench --benchmark_filter=Rasterizer
add_executable(rasterpipe_bench bench_pipeline.cpp)
# rasterpipe_oiio_module_code: the textured-floor benchmark decodes its texture in-process.
target_link_libraries(rasterpipe_bench PRIVATE rasterpipe_gltf rasterpipe_scene rasterpipe_pipeline rasterpipe_oiio_module_code
  benchmark::benchmark rasterpipe_warnings)
target_compile_definitions(rasterpipe_bench PRIVATE RASTERPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
