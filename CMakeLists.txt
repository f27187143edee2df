cmake_minimum_required(VERSION 3.25)
project(rasterpipe VERSION 0.1.0 LANGUAGES CXX)

# The tool is only useful fast: Release unless the caller (or a preset) says otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RASTERPIPE_BUILD_TESTS "Build the unit and golden-image tests" ON)
option(RASTERPIPE_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)
option(RASTERPIPE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
option(RASTERPIPE_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

# Every dependency comes from a Debian 12 package; nothing is vendored or downloaded.
find_package(OpenImageIO REQUIRED)
# Debian 12's OpenImageIO config names an include directory that may not exist (opencv4).
include(${PROJECT_SOURCE_DIR}/cmake/DropMissingIncludeDirectories.cmake)
rasterpipe_drop_missing_include_directories(OpenImageIO::OpenImageIO)
find_package(PNG REQUIRED)
find_package(TinyGLTF REQUIRED)
# CLI11 (libcli11-dev, header-only): the command line of src/cli and bench/llvmpipe_bench.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
# Google Highway: the rasterizer's SIMD kernels, one binary for SSE4, AVX2 and AVX-512.
find_package(hwy REQUIRED)
if(RASTERPIPE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(RASTERPIPE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Project-wide warning flags, applied to our own targets only (not to imported headers).
add_library(rasterpipe_warnings INTERFACE)
target_compile_options(rasterpipe_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${RASTERPIPE_WARNINGS_AS_ERRORS}>:-Werror>)
# No fused multiply-add contraction: a * b + c must round twice everywhere, so that the tiled
# back end's vectorized loops (and any code built for a target with FMA) compute the same
# doubles as the reference back end. GCC contracts by default in C++, even with -std=c++20.
add_compile_options(-ffp-contract=off)

# Header-only math: vectors, matrices, the basic TMs.
add_library(rasterpipe_math INTERFACE)
include(GNUInstallDirs)
# Installed, the headers are under <prefix>/include (packaging/CMakeLists.txt).
target_include_directories(rasterpipe_math INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(rasterpipe_math INTERFACE cxx_std_20)

if(RASTERPIPE_BUILD_FUZZERS)
  # Instrument every library for coverage-guided fuzzing, not just the fuzz targets.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# Everything installed without a component of its own is the tool (the `rasterpipe` Debian
# package); headers, libraries and the package config are `development` (packaging/).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME runtime)
add_subdirectory(src)
# OpenGL ES on Mesa's llvmpipe: the outside reference of the differential tests and of the
# benchmark comparator (built only when EGL and GLES are found).
if(RASTERPIPE_BUILD_TESTS OR RASTERPIPE_BUILD_BENCHMARKS)
  add_subdirectory(gl_reference)
endif()

if(RASTERPIPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RASTERPIPE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)
# cmake --install and cpack: the libraries, headers, package config, desktop files.
add_subdirectory(packaging)
