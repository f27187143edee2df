rasterpipe_add_unit_test(pipeline_tests
  SOURCES test_stages.cpp test_clipping.cpp test_fill_rule.cpp test_interpolation.cpp test_render.cpp
  LIBS rasterpipe_scene rasterpipe_pipeline)
