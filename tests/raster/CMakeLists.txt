# The back-end contract (raster_backend.hpp), run against every back end, and the back ends'
# equivalence and determinism on real scenes (issue 10, "Exactness").
rasterpipe_add_unit_test(raster_tests
  SOURCES backend_test_support.cpp
          test_backend_contract.cpp
          test_backend_fill_rule.cpp
          test_backend_shading.cpp
          test_backend_lines_points.cpp
          test_backend_random_frames.cpp
          test_hidden_surface_removal.cpp
  LIBS rasterpipe_pipeline rasterpipe_parallel)
rasterpipe_add_unit_test(raster_equivalence_tests
  SOURCES backend_test_support.cpp test_backend_equivalence.cpp
  LIBS rasterpipe_scene rasterpipe_pipeline rasterpipe_parallel)
