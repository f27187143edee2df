# rasterpipe_orientation: every orientation representation of Parent ch. 2, their
# conversions, gimbal-lock analysis, orthonormalization, drift measurement, interpolation and
# the SPEC syntax shared by `rasterpipe orient` and the scene loader. Most of it is templates
# in include/rasterpipe/orientation/; the sources here are the non-template parts.
add_library(rasterpipe_orientation STATIC
  drift.cpp
  gimbal_lock.cpp
  spec.cpp)
target_link_libraries(rasterpipe_orientation
  PUBLIC rasterpipe_math rasterpipe_io
  PRIVATE rasterpipe_warnings)
