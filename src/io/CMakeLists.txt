add_library(rasterpipe_io STATIC atomic_output.cpp interrupt.cpp data_uri.cpp file_confinement.cpp json_nesting.cpp memory_budget.cpp
  stop_request.cpp)
target_link_libraries(rasterpipe_io PUBLIC rasterpipe_math PRIVATE rasterpipe_warnings)
# Linked into the OpenImageIO module (src/oiio) as well as into executables.
set_target_properties(rasterpipe_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
