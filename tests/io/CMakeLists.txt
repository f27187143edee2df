# The input policy's parts (docs/reliability.md): confinement, data: URIs, memory budget, nesting;
# writing outputs: atomically, and cleaned up on an interrupt ("Nothing lost").
rasterpipe_add_unit_test(io_tests
  SOURCES test_file_confinement.cpp test_data_uri.cpp test_memory_budget.cpp test_atomic_output.cpp test_interrupt.cpp
  LIBS rasterpipe_io)
