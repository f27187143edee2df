# The display pipeline: one stage per file (docs/architecture.md), the rasterizer back end,
# and the CPU shader programs.
add_library(rasterpipe_pipeline STATIC
  object_to_world.cpp
  world_to_eye.cpp
  eye_to_clip.cpp
  clip_to_frustum.cpp
  perspective_divide.cpp
  ndc_to_screen.cpp
  primitive_assembly.cpp
  back_face_cull.cpp
  render.cpp
  triangle_stages.cpp
  fused_front_end.cpp
  front_end_choice.cpp
  render_memory.cpp
  frame_lighting.cpp
  frame_shaders.cpp
  aov.cpp
  ${PROJECT_SOURCE_DIR}/src/raster/sample_pattern.cpp
  ${PROJECT_SOURCE_DIR}/src/raster/triangle_setup.cpp
  ${PROJECT_SOURCE_DIR}/src/raster/fragment_batch.cpp
  ${PROJECT_SOURCE_DIR}/src/raster/fragment_quad.cpp
  ${PROJECT_SOURCE_DIR}/src/raster/batch_interpolation.cpp
  ${PROJECT_SOURCE_DIR}/src/raster/block_coverage.cpp
  ${PROJECT_SOURCE_DIR}/src/raster/line_point_rasterizer.cpp
  ${PROJECT_SOURCE_DIR}/src/raster/reference_backend.cpp
  ${PROJECT_SOURCE_DIR}/src/raster/tiled_backend.cpp
  ${PROJECT_SOURCE_DIR}/src/raster/backend_factory.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/camera.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/world_bounds.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/texture_sampling.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/base_color.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/unlit_shader.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/environment_light.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/split_sum_brdf.cpp
  ${PROJECT_SOURCE_DIR}/src/scene/studio_environment.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/lambert_shader.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/punctual_light.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/surface_normal.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/pbr_shader.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/triangle_barycentrics.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/classic_lighting.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/flat_shader.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/gouraud_shader.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/blinn_phong_shader.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/debug_views.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/normals_view.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/depth_view.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/uv_view.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/wireframe_view.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/overdraw_view.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/clipped_view.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/mip_level_view.cpp
  ${PROJECT_SOURCE_DIR}/shaders-cpu/facing_view.cpp)
# The source root, for the shaders-cpu/ headers; not installed (no public header includes them).
target_include_directories(rasterpipe_pipeline PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(rasterpipe_pipeline PUBLIC rasterpipe_math rasterpipe_image rasterpipe_parallel rasterpipe_io PRIVATE rasterpipe_warnings hwy::hwy)
