# Command-line contract tests (label "cli").
add_test(NAME cli.render_bad_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_bad_input.sh $<TARGET_FILE:rasterpipe>)
set_tests_properties(cli.render_bad_input PROPERTIES LABELS cli)
add_test(NAME cli.bench_command
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_command.sh $<TARGET_FILE:rasterpipe>)
set_tests_properties(cli.bench_command PROPERTIES LABELS cli)
