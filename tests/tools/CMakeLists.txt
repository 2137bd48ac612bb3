# The include-graph check on the real tree, and on a fixture with a forbidden edge (it must fail
# and name the file, line and edge).
add_test(NAME tools.include_graph
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGRAPH_FILE=${CMAKE_BINARY_DIR}/domain_graph.txt
          -DDOC_FILE=${PROJECT_SOURCE_DIR}/docs/architecture.md -P ${PROJECT_SOURCE_DIR}/tools/check_includes.cmake)

add_test(NAME tools.include_graph_rejects_forbidden_edge
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/forbidden_include
          -DGRAPH_FILE=${CMAKE_BINARY_DIR}/domain_graph.txt -P ${PROJECT_SOURCE_DIR}/tools/check_includes.cmake)
set_tests_properties(tools.include_graph_rejects_forbidden_edge PROPERTIES
  PASS_REGULAR_EXPRESSION "src/math/uses_sim.cpp:3: forbidden include: math -> sim")

# The command line (DECK.md section 5): --version answers; the subcommands that need later
# capabilities say so and exit with status 2, writing nothing; a bad command line exits non-zero.
function(openpost_cli_test name status regex)
  add_test(NAME app.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:openpost>;${ARGN}" -DEXPECT_STATUS=${status}
            "-DEXPECT_OUTPUT=${regex}" -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
endfunction()

openpost_cli_test(version 0 "^openpost ${PROJECT_VERSION}\n$" --version)
openpost_cli_test(help 0 "run.*check.*vars" --help)
openpost_cli_test(vars_not_yet_available 2 "openpost vars: not yet available" vars)
openpost_cli_test(check_not_yet_available 2 "openpost check: not yet available"
                  check ${PROJECT_SOURCE_DIR}/examples/nesc_case6_sphere_drop.deck)
openpost_cli_test(run_not_yet_available 2 "openpost run: not yet available"
                  run ${PROJECT_SOURCE_DIR}/examples/nesc_case6_sphere_drop.deck)
openpost_cli_test(missing_deck_is_a_deck_error 2 "no_such.deck: error: cannot open the deck: No such file"
                  check no_such.deck)
openpost_cli_test(no_subcommand_is_a_usage_error 1 "subcommand")
openpost_cli_test(unknown_option_is_a_usage_error 1 "--frobnicate" check --frobnicate x.deck)
