# rasterpipe_debug: placeholder until its issue lands; the owner replaces this with a real library.
add_library(rasterpipe_debug INTERFACE)
target_link_libraries(rasterpipe_debug INTERFACE rasterpipe_math)
