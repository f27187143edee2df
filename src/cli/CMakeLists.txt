# What the tool shares with the llvmpipe comparator (bench/llvmpipe_bench.cpp): the shared
# options on CLI11 and the benchmark frame loop with its one-line report.
add_library(rasterpipe_cli_support STATIC arguments.cpp camera_arguments.cpp frame_timing.cpp shading_arguments.cpp threshold_arguments.cpp verbosity.cpp)
target_include_directories(rasterpipe_cli_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rasterpipe_cli_support PUBLIC rasterpipe_scene rasterpipe_pipeline rasterpipe_io rasterpipe_image
  rasterpipe_oiio_loader rasterpipe_thresholds CLI11::CLI11
  PRIVATE rasterpipe_warnings)

# The commands and the command line they make (command_line.hpp), linked into the tool and
# into the generator of its man page and completion.
add_library(rasterpipe_commands STATIC
  command_line.cpp
  command_render.cpp
  reference_check.cpp
  command_thumbnail.cpp
  command_thumbnails.cpp
  command_turntable.cpp
  output_template.cpp
  thumbnail_inputs.cpp
  framed_view.cpp
  standard_output.cpp
  command_orient.cpp
  command_compare.cpp
  command_trace.cpp
  command_stages.cpp
  command_bench.cpp
  command_animate.cpp
  command_drift.cpp
  frame_statistics.cpp
  scene_warnings.cpp)
# No OpenImageIO here (it costs ~0.5 s of start-up, docs/performance.md, "Start-up"): `compare`, texture
# decoding and non-PNG writes run in librasterpipe_oiio.so (src/oiio), built beside the
# executable and loaded on first use. command_line.cpp includes only OpenImageIO's version
# header (the include directory is the system's), for --version.
target_link_libraries(rasterpipe_commands PUBLIC
  rasterpipe_scene rasterpipe_pipeline rasterpipe_image rasterpipe_io
  rasterpipe_orientation rasterpipe_animation rasterpipe_parallel rasterpipe_thresholds rasterpipe_oiio_loader rasterpipe_gltf
  rasterpipe_debug rasterpipe_cli_support nlohmann_json::nlohmann_json
  PRIVATE rasterpipe_warnings)
target_compile_definitions(rasterpipe_commands PUBLIC RASTERPIPE_VERSION="${PROJECT_VERSION}"
  PRIVATE RASTERPIPE_TINYGLTF_VERSION="${TinyGLTF_VERSION}")

add_executable(rasterpipe main.cpp)
target_link_libraries(rasterpipe PRIVATE rasterpipe_commands rasterpipe_warnings)
add_dependencies(rasterpipe rasterpipe_oiio_module)
include(GNUInstallDirs)
install(TARGETS rasterpipe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The man page and the bash completion, generated from the command line at build time
# (manual_generator.cpp) and installed with the tool.
add_executable(rasterpipe_manual manual_generator.cpp)
target_link_libraries(rasterpipe_manual PRIVATE rasterpipe_commands rasterpipe_warnings)
set(RASTERPIPE_MAN_PAGE ${CMAKE_CURRENT_BINARY_DIR}/rasterpipe.1)
set(RASTERPIPE_COMPLETION ${CMAKE_CURRENT_BINARY_DIR}/rasterpipe.bash)
add_custom_command(OUTPUT ${RASTERPIPE_MAN_PAGE} ${RASTERPIPE_COMPLETION}
  COMMAND rasterpipe_manual ${RASTERPIPE_MAN_PAGE} ${RASTERPIPE_COMPLETION}
  DEPENDS rasterpipe_manual
  COMMENT "Generating the man page rasterpipe.1 and the bash completion")
add_custom_target(rasterpipe_manual_files ALL DEPENDS ${RASTERPIPE_MAN_PAGE} ${RASTERPIPE_COMPLETION})
install(FILES ${RASTERPIPE_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${RASTERPIPE_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME rasterpipe)
