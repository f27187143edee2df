# What `cmake --install` puts where, and the Debian packages `cpack -G DEB` makes of it.
#
# Two install components, two Debian packages:
#   runtime      (package rasterpipe)      bin/rasterpipe, lib/rasterpipe/librasterpipe_oiio.so
#                (src/cli, src/oiio), the freedesktop thumbnailer entry and MIME types; the
#                man page and bash completion when src/cli installs them
#   development  (package rasterpipe-dev)  include/rasterpipe/**, the static libraries the
#                headers need, and the CMake package config (find_package(rasterpipe))
# Does not install: tests, benchmarks, the llvmpipe reference, fuzz targets, scenes.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---- The libraries and headers --------------------------------------------------------
# Every library the public headers' implementation is made of, and what they link privately
# (a static library's private dependencies are part of its link interface, so they must be
# exported too). rasterpipe_warnings carries only compile options, which an exported
# $<LINK_ONLY:…> dependency never applies downstream.
set(rasterpipe_exported_libraries
  rasterpipe_math rasterpipe_warnings rasterpipe_io rasterpipe_parallel rasterpipe_image
  rasterpipe_pipeline rasterpipe_orientation rasterpipe_animation rasterpipe_oiio_loader
  rasterpipe_gltf rasterpipe_scene rasterpipe_thresholds rasterpipe_debug)

# rasterpipe::rasterpipe, the one target a downstream project links.
add_library(rasterpipe_package INTERFACE)
target_link_libraries(rasterpipe_package INTERFACE
  rasterpipe_scene rasterpipe_gltf rasterpipe_pipeline rasterpipe_image rasterpipe_io rasterpipe_parallel
  rasterpipe_orientation rasterpipe_animation rasterpipe_thresholds rasterpipe_debug rasterpipe_math)
set_target_properties(rasterpipe_package PROPERTIES EXPORT_NAME rasterpipe)

# Exported as rasterpipe::scene, rasterpipe::pipeline, … (the prefix is the namespace's).
foreach(library IN LISTS rasterpipe_exported_libraries ITEMS rasterpipe_compare)
  string(REGEX REPLACE "^rasterpipe_" "" export_name "${library}")
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${export_name})
endforeach()

install(TARGETS ${rasterpipe_exported_libraries} rasterpipe_package EXPORT rasterpipeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The comparison library's headers use OpenImageIO's ImageBuf: its own export set, loaded by
# find_package(rasterpipe COMPONENTS compare) only, so that a project without OpenImageIO's
# development files can still use the rest.
install(TARGETS rasterpipe_compare EXPORT rasterpipeCompareTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/rasterpipe DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  COMPONENT development)

# ---- The CMake package config -----------------------------------------------------------
set(rasterpipe_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/rasterpipe)
install(EXPORT rasterpipeTargets NAMESPACE rasterpipe:: DESTINATION ${rasterpipe_config_dir}
  COMPONENT development)
install(EXPORT rasterpipeCompareTargets NAMESPACE rasterpipe:: DESTINATION ${rasterpipe_config_dir}
  COMPONENT development)
configure_package_config_file(rasterpipeConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rasterpipeConfig.cmake
  INSTALL_DESTINATION ${rasterpipe_config_dir})
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rasterpipeConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rasterpipeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/rasterpipeConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/DropMissingIncludeDirectories.cmake
  DESTINATION ${rasterpipe_config_dir} COMPONENT development)

# ---- The desktop: freedesktop thumbnailer entry and MIME types -----------------------------
# File managers run `rasterpipe thumbnail %i %o --size %s` for these MIME types
# (freedesktop thumbnailer specification); the MIME XML declares them for systems whose
# shared-mime-info does not (Debian 12's 2.2 does: the definitions agree).
install(FILES rasterpipe.thumbnailer DESTINATION ${CMAKE_INSTALL_DATADIR}/thumbnailers COMPONENT runtime)
install(FILES rasterpipe-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME rasterpipe.xml
  COMPONENT runtime)

# ---- cpack -G DEB ---------------------------------------------------------------------------
include(${CMAKE_CURRENT_SOURCE_DIR}/debian_package.cmake)
