# Animation (issue 12): curves, arc length and easing.
rasterpipe_add_unit_test(animation_tests
  SOURCES
    test_position_curve.cpp
    test_arc_length.cpp
    test_easing.cpp
    test_keyframe_sampler.cpp
  LIBS rasterpipe_animation)
