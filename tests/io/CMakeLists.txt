# The input policy's parts (docs/reliability.md): confinement, data: URIs, memory budget, nesting.
rasterpipe_add_unit_test(io_tests
  SOURCES test_file_confinement.cpp test_data_uri.cpp test_memory_budget.cpp
  LIBS rasterpipe_io)
