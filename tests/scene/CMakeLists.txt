# Texture sampling: the level-of-detail rules, mip level selection, filters.
rasterpipe_add_unit_test(scene_tests
  SOURCES test_texture_lod.cpp test_texture_extreme_coordinates.cpp test_texture_wrap.cpp
  LIBS rasterpipe_pipeline)

# Camera controls (VTK-style), automatic framing at any scale, --orient about the bounds' centre.
rasterpipe_add_unit_test(camera_control_tests
  SOURCES test_camera_framing.cpp test_camera_controls.cpp test_model_orientation.cpp
  LIBS rasterpipe_scene)
