# rasterpipe_animation: curves through positions, arc-length parameterization, easing and the
# keyframe tracks of JSON scenes (Parent ch. 3). glTF's own samplers are in src/gltf.
add_library(rasterpipe_animation STATIC
  arc_length.cpp
  easing.cpp
  frame_plan.cpp
  keyframe_sampler.cpp
  position_curve.cpp)
target_link_libraries(rasterpipe_animation
  PUBLIC rasterpipe_math rasterpipe_orientation rasterpipe_io
  PRIVATE rasterpipe_warnings)
