# rasterpipe_gltf: placeholder until its issue lands; the owner replaces this with a real library.
add_library(rasterpipe_gltf INTERFACE)
target_link_libraries(rasterpipe_gltf INTERFACE rasterpipe_math)
