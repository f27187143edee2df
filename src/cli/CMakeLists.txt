# What the tool shares with the llvmpipe comparator (bench/llvmpipe_bench.cpp): option parsing
# and the benchmark frame loop with its one-line report.
add_library(rasterpipe_cli_support STATIC arguments.cpp frame_timing.cpp shading_arguments.cpp)
target_include_directories(rasterpipe_cli_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rasterpipe_cli_support PUBLIC rasterpipe_scene rasterpipe_pipeline rasterpipe_io rasterpipe_image
  rasterpipe_oiio_loader
  PRIVATE rasterpipe_warnings)

add_executable(rasterpipe
  main.cpp
  command_render.cpp
  command_orient.cpp
  command_compare.cpp
  command_trace.cpp
  command_stages.cpp
  command_bench.cpp
  command_animate.cpp
  command_drift.cpp
  frame_statistics.cpp
  scene_warnings.cpp)
# No OpenImageIO here (it costs ~0.5 s of start-up, docs/performance.md, "Start-up"): `compare`, texture
# decoding and non-PNG writes run in librasterpipe_oiio.so (src/oiio), built beside the
# executable and loaded on first use.
target_link_libraries(rasterpipe PRIVATE
  rasterpipe_scene rasterpipe_pipeline rasterpipe_image rasterpipe_io
  rasterpipe_orientation rasterpipe_animation rasterpipe_parallel rasterpipe_thresholds rasterpipe_oiio_loader rasterpipe_gltf
  rasterpipe_debug rasterpipe_cli_support rasterpipe_warnings)
add_dependencies(rasterpipe rasterpipe_oiio_module)
target_link_libraries(rasterpipe PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(rasterpipe PRIVATE RASTERPIPE_VERSION="${PROJECT_VERSION}")
include(GNUInstallDirs)
install(TARGETS rasterpipe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
