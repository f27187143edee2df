# PNG through libpng; other formats through the OpenImageIO module (src/oiio), loaded on use.
add_library(rasterpipe_image STATIC color.cpp framebuffer.cpp huge_page_allocator.cpp png_reader.cpp png_writer.cpp
  png_output.cpp image_encoding.cpp tone_mapping.cpp srgb_tables.cpp)
target_link_libraries(rasterpipe_image PUBLIC rasterpipe_math rasterpipe_io rasterpipe_parallel
  PRIVATE PNG::PNG rasterpipe_oiio_loader rasterpipe_warnings)
