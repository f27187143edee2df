# OpenGL ES 3 on Mesa's llvmpipe (EGL surfaceless): the outside reference of the differential
# tests (tests/gltf/gl_reference/) and of the benchmark comparator (bench/llvmpipe_bench.cpp).
# Built when the EGL and OpenGL ES 3 development files are found (Debian: libegl-dev,
# libgles-dev, with Mesa's libegl-mesa0 and libgl1-mesa-dri at run time); users test for the
# target rasterpipe_gl_reference.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(RASTERPIPE_GLES QUIET IMPORTED_TARGET egl glesv2)
endif()
if(RASTERPIPE_GLES_FOUND)
  add_library(rasterpipe_gl_reference STATIC gles_context.cpp gles_scene_renderer.cpp)
  target_include_directories(rasterpipe_gl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(rasterpipe_gl_reference PUBLIC rasterpipe_scene rasterpipe_image PkgConfig::RASTERPIPE_GLES
    PRIVATE rasterpipe_warnings)
endif()
