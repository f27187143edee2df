# Images: the libpng PNG writer and reader against OpenImageIO's, the format dispatch, the
# huge-page allocator of the framebuffer.
# Links the OpenImageIO module's code directly (reading back, the OpenImageIO writer).
rasterpipe_add_unit_test(image_tests
  SOURCES test_png_writer.cpp test_png_reader.cpp test_huge_page_allocator.cpp test_image_write_failures.cpp
    test_srgb_tables.cpp test_image_encoding.cpp
  LIBS rasterpipe_image rasterpipe_oiio rasterpipe_oiio_module_code OpenImageIO::OpenImageIO PNG::PNG)
