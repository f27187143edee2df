# rasterpipe_orientation: placeholder until its issue lands; the owner replaces this with a real library.
add_library(rasterpipe_orientation INTERFACE)
target_link_libraries(rasterpipe_orientation INTERFACE rasterpipe_math)
