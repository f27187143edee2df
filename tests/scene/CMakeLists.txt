# Texture sampling: the level-of-detail rules, mip level selection, filters.
rasterpipe_add_unit_test(scene_tests
  SOURCES test_texture_lod.cpp test_texture_extreme_coordinates.cpp test_texture_wrap.cpp
  LIBS rasterpipe_pipeline)
