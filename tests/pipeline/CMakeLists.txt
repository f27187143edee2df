rasterpipe_add_unit_test(pipeline_tests
  SOURCES test_stages.cpp test_clipping.cpp test_fill_rule.cpp test_interpolation.cpp test_render.cpp
    test_fused_front_end.cpp
  LIBS rasterpipe_scene rasterpipe_pipeline)
