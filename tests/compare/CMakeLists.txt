# Tests of rasterpipe_compare (label unit) and of `rasterpipe compare` (label cli).
rasterpipe_add_unit_test(compare_tests
  SOURCES test_thresholds.cpp test_image_comparison.cpp test_ssim.cpp test_base64.cpp test_pictures.cpp
  LIBS rasterpipe_compare)
