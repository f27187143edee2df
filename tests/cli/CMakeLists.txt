# Command-line contract tests (label "cli").
add_test(NAME cli.render_bad_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_bad_input.sh $<TARGET_FILE:rasterpipe>)
set_tests_properties(cli.render_bad_input PROPERTIES LABELS cli)

# Start-up (docs/performance.md, "Start-up"): which commands load OpenImageIO, and the executable
# without its OpenImageIO module (and installed, with it).
add_test(NAME cli.startup_libraries
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/startup_libraries.sh $<TARGET_FILE:rasterpipe> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.missing_oiio_module
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/missing_oiio_module.sh $<TARGET_FILE:rasterpipe> ${PROJECT_SOURCE_DIR}
    ${PROJECT_BINARY_DIR})
set_tests_properties(cli.startup_libraries cli.missing_oiio_module PROPERTIES LABELS cli)
add_test(NAME cli.bench_command
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_command.sh $<TARGET_FILE:rasterpipe>)
set_tests_properties(cli.bench_command PROPERTIES LABELS cli)
# Hostile input (docs/reliability.md): confinement, data: URIs, versions, limits, warnings,
# non-finite numbers, stages' output folder.
add_test(NAME cli.hostile_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_input.sh $<TARGET_FILE:rasterpipe> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.hostile_input PROPERTIES LABELS cli)
# --hidden-surface-removal on|off: the same picture, fewer fragments shaded (docs/performance.md).
add_test(NAME cli.hidden_surface_option
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hidden_surface_option.sh $<TARGET_FILE:rasterpipe>)
set_tests_properties(cli.hidden_surface_option PROPERTIES LABELS cli)

# Nothing lost and determinism (docs/reliability.md): a write that fails (a file-size limit for
# a full disk), SIGINT and SIGTERM sent to a running process, and byte-identical outputs for
# --threads 1, 2, 3, 7 and run to run on every command that writes images.
foreach(script output_write_failures output_interrupted determinism)
  add_test(NAME cli.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:rasterpipe> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${script} PROPERTIES LABELS cli)
endforeach()

# The command line (CLI11): --help, --version, --quiet/--verbose, bad command lines; and the
# man page and bash completion generated from it (src/cli/manual_generator.cpp), installed.
add_test(NAME cli.command_line
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/command_line.sh $<TARGET_FILE:rasterpipe> ${PROJECT_SOURCE_DIR}
    ${PROJECT_VERSION} ${OpenImageIO_VERSION} ${TinyGLTF_VERSION})
add_test(NAME cli.manual_and_completion
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/manual_and_completion.sh $<TARGET_FILE:rasterpipe>
    ${PROJECT_BINARY_DIR}/src/cli/rasterpipe.1 ${PROJECT_BINARY_DIR}/src/cli/rasterpipe.bash ${PROJECT_BINARY_DIR})
set_tests_properties(cli.command_line cli.manual_and_completion PROPERTIES LABELS cli)
# --camera-* , --up and --orient (src/cli/camera_arguments.hpp) on render, stages and animate.
add_test(NAME cli.camera_options
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/camera_options.sh $<TARGET_FILE:rasterpipe> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.camera_options PROPERTIES LABELS cli)
# --environment FILE.hdr (docs/shading.md): a .hdr written by oiiotool lights a sphere as the
# white furnace says; a bad or missing file exits 2 naming it.
add_test(NAME cli.environment_option
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/environment_option.sh $<TARGET_FILE:rasterpipe>)
set_tests_properties(cli.environment_option PROPERTIES LABELS cli)
# The outputs of docs/shading.md: 16-bit PNG, OpenEXR, transparent background, AOVs, read back
# with oiiotool; refused bit depths and AOVs; tone mapping in trace and stages.
add_test(NAME cli.output_formats
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_formats.sh $<TARGET_FILE:rasterpipe>)
set_tests_properties(cli.output_formats PROPERTIES LABELS cli)

# The commands of issue 14: render --reference (golden pictures as one flag), thumbnail (the
# freedesktop thumbnailer's contract), thumbnails (many at once), turntable, and the output
# options (-o -, --resolution, --max-input-size, name templates).
foreach(script reference_check thumbnail_command thumbnails_command turntable_command output_options)
  add_test(NAME cli.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:rasterpipe> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${script} PROPERTIES LABELS cli)
endforeach()
