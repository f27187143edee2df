# The OpenImageIO module (include/rasterpipe/oiio/oiio_module.hpp): every use of OpenImageIO
# outside the unit tests goes through it, so that the `rasterpipe` executable does not link
# OpenImageIO and its ~250 shared libraries (docs/performance.md, "Start-up").

# The loader: finds librasterpipe_oiio.so and dlopens it on first use. No OpenImageIO here.
include(GNUInstallDirs)
file(RELATIVE_PATH oiio_module_relative_dir "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}/rasterpipe")
add_library(rasterpipe_oiio_loader STATIC oiio_module_loader.cpp)
target_include_directories(rasterpipe_oiio_loader PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_compile_definitions(rasterpipe_oiio_loader PRIVATE
  RASTERPIPE_VERSION="${PROJECT_VERSION}" RASTERPIPE_OIIO_MODULE_RELATIVE_DIR="${oiio_module_relative_dir}")
target_link_libraries(rasterpipe_oiio_loader PUBLIC rasterpipe_math PRIVATE ${CMAKE_DL_LIBS} rasterpipe_warnings)

# What the module does with OpenImageIO besides `compare` (src/compare): writing images in
# formats other than PNG, decoding textures. Position-independent: it goes into the module.
add_library(rasterpipe_oiio STATIC oiio_image_writer.cpp oiio_image_decoder.cpp)
target_link_libraries(rasterpipe_oiio PUBLIC rasterpipe_math rasterpipe_io
  PRIVATE OpenImageIO::OpenImageIO rasterpipe_warnings)
set_target_properties(rasterpipe_oiio PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The implementation of the interface and its entry point, as objects: linked into the
# module below, and directly into tests and benchmarks that decode textures (they link
# OpenImageIO anyway; the loader then finds the entry point without dlopen).
add_library(rasterpipe_oiio_module_code OBJECT oiio_module_entry.cpp)
set_target_properties(rasterpipe_oiio_module_code PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(rasterpipe_oiio_module_code PRIVATE RASTERPIPE_VERSION="${PROJECT_VERSION}")
target_link_libraries(rasterpipe_oiio_module_code PUBLIC rasterpipe_oiio rasterpipe_compare PRIVATE rasterpipe_warnings)

# librasterpipe_oiio.so, built next to the executable (src/cli), where the loader looks first.
add_library(rasterpipe_oiio_module MODULE)
target_link_libraries(rasterpipe_oiio_module PRIVATE rasterpipe_oiio_module_code)
set_target_properties(rasterpipe_oiio_module PROPERTIES
  OUTPUT_NAME rasterpipe_oiio PREFIX lib LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/src/cli
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oiio_module.map)
# Only the entry point is exported; the static libraries' symbols stay inside (so they
# neither clash with nor bind to the executable's copies); every symbol must resolve now.
target_link_options(rasterpipe_oiio_module PRIVATE
  -Wl,--exclude-libs,ALL -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/oiio_module.map -Wl,-z,defs)
install(TARGETS rasterpipe_oiio_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/rasterpipe)
