add_library(rasterpipe_image STATIC color.cpp framebuffer.cpp png_output.cpp)
target_link_libraries(rasterpipe_image PUBLIC rasterpipe_math rasterpipe_io rasterpipe_parallel
  PRIVATE OpenImageIO::OpenImageIO rasterpipe_warnings)
