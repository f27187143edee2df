# rasterpipe_debug: the pipeline debugger (docs/debugging.md): the tracer that records what
# a real render did to a pixel or a triangle, its text and JSON reports, and the pictures of
# every space for `rasterpipe stages`.
add_library(rasterpipe_debug STATIC
  pipeline_tracer.cpp
  trace_json.cpp
  trace_text.cpp
  trace_target.cpp
  bitmap_font.cpp
  line_chart.cpp
  stage_recorder.cpp
  stage_pictures.cpp)
target_include_directories(rasterpipe_debug PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(rasterpipe_debug
  PUBLIC rasterpipe_math rasterpipe_pipeline rasterpipe_scene rasterpipe_gltf rasterpipe_image
  PRIVATE nlohmann_json::nlohmann_json rasterpipe_warnings)
