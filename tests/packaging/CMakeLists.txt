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
# The .deb installed with apt-get into a clean Debian 12 root (debootstrap), pulling its
# dependencies from the archive: needs root and the network; ~5 minutes the first time on a
# machine, ~1 minute with its cache (deb_clean_install.sh says what it proves and what not).
add_test(NAME packaging.deb_clean_install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_clean_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(packaging.deb_clean_install PROPERTIES LABELS "packaging;clean-root" TIMEOUT 1500
  RESOURCE_LOCK packaging_install SKIP_RETURN_CODE 77)
