# `cpack -G DEB` (run in the build directory): rasterpipe_<version>_amd64.deb, the tool, and
# rasterpipe-dev_<version>_amd64.deb, headers, static libraries and the CMake package config.
#
# The tool's Depends come from dpkg-shlibdeps (package dpkg-dev) over the installed ELF files,
# the executable and the OpenImageIO module, so they name exactly the Debian 12 library
# packages they link (libtbb12, libpng16-16, libtinygltf2d, libopenimageio2.4, …). The
# development package's Depends are the development packages that the package config looks
# for (packaging/rasterpipeConfig.cmake.in, find_dependency): keep the two lists in step.
# Tested by tests/packaging/deb_package.sh. Does not: sign packages, or make a source package.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rasterpipe)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "rasterpipe")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "rasterpipe developers <rasterpipe@invalid>")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME rasterpipe)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "headless CPU renderer of glTF 2.0 scenes to PNG
rasterpipe renders glTF 2.0 (.gltf, .glb) and its own JSON scenes to PNG on the CPU, with no
OpenGL context, GPU, browser or X server: thumbnails (with a freedesktop thumbnailer entry
for file managers), pictures for CI with built-in image comparison, animations, and a
pipeline debugger that traces a pixel through every stage of the display pipeline.")

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME rasterpipe-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
  "libtbb-dev, libpng-dev, libtinygltf-dev, nlohmann-json3-dev (>= 3.10), libhwy-dev")
# find_package(rasterpipe COMPONENTS compare) needs OpenImageIO's development files.
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SUGGESTS "libopenimageio-dev")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION "headless CPU renderer of glTF 2.0 scenes: development files
The C++20 headers, static libraries and CMake package config of rasterpipe:
find_package(rasterpipe CONFIG REQUIRED) and target_link_libraries(app rasterpipe::rasterpipe)
render scenes, load glTF, convert orientations and trace the pipeline from a program.")

include(CPack)
