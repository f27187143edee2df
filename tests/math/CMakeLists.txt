rasterpipe_add_unit_test(math_tests
  SOURCES test_matrices.cpp test_transforms.cpp
  LIBS rasterpipe_math)
