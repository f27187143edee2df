add_executable(rasterpipe
  main.cpp
  arguments.cpp
  command_render.cpp
  command_orient.cpp
  command_compare.cpp
  command_trace.cpp
  command_stages.cpp
  command_bench.cpp
  frame_statistics.cpp)
target_link_libraries(rasterpipe PRIVATE
  rasterpipe_scene rasterpipe_pipeline rasterpipe_image rasterpipe_io
  rasterpipe_orientation rasterpipe_parallel rasterpipe_compare rasterpipe_gltf rasterpipe_debug
  rasterpipe_warnings)
target_link_libraries(rasterpipe PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(rasterpipe PRIVATE RASTERPIPE_VERSION="${PROJECT_VERSION}")
