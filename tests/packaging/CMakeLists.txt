# Installation and packaging (label "packaging"): `cmake --install` and a downstream project
# built with find_package(rasterpipe); the freedesktop files; `cpack -G DEB` and its packages.
add_test(NAME packaging.install_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME packaging.desktop_files
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/desktop_files.sh ${PROJECT_SOURCE_DIR})
add_test(NAME packaging.deb_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_package.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(packaging.install_consumer packaging.desktop_files packaging.deb_package
  PROPERTIES LABELS packaging)
# Both install the whole build (cmake --install, cpack), which the full build of a test run
# has made; one at a time, since each keeps a core busy compiling or compressing.
set_tests_properties(packaging.install_consumer packaging.deb_package PROPERTIES RESOURCE_LOCK packaging_install)
