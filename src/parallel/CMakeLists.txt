# Threads: a oneTBB thread limit for `--threads N` (include/rasterpipe/parallel/).
add_library(rasterpipe_parallel STATIC thread_limit.cpp)
target_link_libraries(rasterpipe_parallel PUBLIC rasterpipe_math TBB::tbb PRIVATE rasterpipe_warnings)
