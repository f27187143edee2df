# rasterpipe_compare: placeholder until its issue lands; the owner replaces this with a real library.
add_library(rasterpipe_compare INTERFACE)
target_link_libraries(rasterpipe_compare INTERFACE rasterpipe_math)
