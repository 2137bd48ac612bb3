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

# The command line (DECK.md section 5): --version and --help answer; check validates and
# summarises; vars prints the dictionary; run flies the deck (0), refuses a bad deck (2), reports
# an aborted or failed trajectory with its reason (4); a bad command line exits 1.
function(openpost_cli_test name status regex)
  add_test(NAME app.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:openpost>;${ARGN}" -DEXPECT_STATUS=${status}
            "-DEXPECT_OUTPUT=${regex}" -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
endfunction()

set(example ${PROJECT_SOURCE_DIR}/examples/nesc_case6_sphere_drop.deck)
set(bad_decks ${PROJECT_SOURCE_DIR}/tests/decks/bad/validation)
openpost_cli_test(version 0 "^openpost ${PROJECT_VERSION}\n$" --version)
openpost_cli_test(help 0 "run.*check.*vars" --help)
openpost_cli_test(check_example 0 "nesc_case6_sphere_drop.deck: valid. Units ENGLISH; 2 event\\(s\\)" check ${example})
openpost_cli_test(check_bad_deck 2
  "unknown_input.deck:7:3: error: .*unknown input ALTIT.*did you mean 'ALTITO'.*1 error\\(s\\), 0 warning\\(s\\): nothing was run"
  check ${bad_decks}/unknown_input.deck)
openpost_cli_test(run_bad_deck 2 "UNKNOWN_CHOICE" run ${bad_decks}/unknown_choice.deck)
set(run_dir ${CMAKE_CURRENT_BINARY_DIR}/run)
openpost_cli_test(run_example 0 "final event 100 at t = 30 s" run ${example} -o ${run_dir}/example)
# A file written by a command-line test must match `regex` (the whole text).
function(openpost_output_file_test name file regex)
  add_test(NAME app.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${CMAKE_COMMAND};-E;cat;${file}" -DEXPECT_STATUS=0
            "-DEXPECT_OUTPUT=${regex}" -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
endfunction()
# Angles print in their ranges while the flight keeps them continuous (docs/variables.md): PITI is
# -1000 deg at the event on it (printed 80), -1915 deg at t = 2005 s (printed -115).
openpost_cli_test(run_angle_wrap 0 "final event 3 at t = 2005 s" run ${PROJECT_SOURCE_DIR}/tests/decks/run/angle_wrap.deck
  -o ${run_dir}/angle_wrap)
openpost_output_file_test(run_angle_wrap_trajectory ${run_dir}/angle_wrap/trajectory.csv
  "^TIME\\[s\\],PITI\\[deg\\],EVENT\n0,90,1\n10(90|89)(\\.[0-9]+)?,(80|79\\.9+[0-9]*|80\\.0+[0-9]*),2\n2005,(-115|-115\\.0+[0-9]*|-114\\.9+[0-9]*),3\n$")
set_tests_properties(app.run_angle_wrap_trajectory PROPERTIES DEPENDS app.run_angle_wrap)
openpost_output_file_test(run_example_trajectory ${run_dir}/example/trajectory.csv
  "^TIME\\[s\\],ALTITO\\[ft\\],GDLAT\\[deg\\],LONG\\[deg\\],VELR\\[ft/s\\],DYNP\\[lbf/ft\\^2\\],MACH,EVENT\n0,.*,1\n0.1,.*\n30,16284.44[0-9]*,.*,100\n$")
openpost_output_file_test(run_example_summary ${run_dir}/example/summary.json
  "\"status\": \"done\",\n  \"reason\": \"final event 100 at t = 30 s\"")
# The Python package's tools on that run's folder (docs/plots.md): the files they write, inside it
# (the next run into the folder replaces them with the rest).
openpost_cli_test(plot_example 0 "example/plots/altitude.png\n.*example/plots/mach.svg" plot ${run_dir}/example)
openpost_cli_test(report_example 0 "example/report.html" report ${run_dir}/example)
openpost_cli_test(export_example_kml 0 "example/trajectory.kml" export ${run_dir}/example --kml)
openpost_cli_test(export_example_czml 0 "example.czml" export ${run_dir}/example --czml -o ${run_dir}/example.czml)
openpost_cli_test(export_needs_a_format 1 "give --kml or --czml" export ${run_dir}/example)
openpost_cli_test(plot_missing_folder 2 "no such folder" plot ${run_dir}/nowhere)
set_tests_properties(app.run_example PROPERTIES FIXTURES_SETUP run_example)
set_tests_properties(app.run_example_trajectory app.run_example_summary app.plot_example app.report_example
                     app.export_example_kml app.export_example_czml app.export_needs_a_format
                     PROPERTIES FIXTURES_REQUIRED run_example)
# The vehicle examples run from the command line to their final event (their physics is checked
# in tests/unit/sim/examples_test.cpp).
openpost_cli_test(run_example_delta3_ascent 0 "final event 7 at t = 1343.8" run
  ${PROJECT_SOURCE_DIR}/examples/delta3_ascent.deck -o ${run_dir}/delta3_ascent)
openpost_cli_test(run_example_shuttle_entry 0 "final event 2 at t = 2247.5" run
  ${PROJECT_SOURCE_DIR}/examples/shuttle_entry.deck -o ${run_dir}/shuttle_entry)
openpost_cli_test(run_example_jet_cruise 0 "final event 2 at t = 7200 s" run
  ${PROJECT_SOURCE_DIR}/examples/jet_cruise.deck -o ${run_dir}/jet_cruise)
# The search example converges to the first Hohmann impulse (tests/unit/optimize checks the value).
openpost_cli_test(run_example_transfer_burn_search 0 "search converged" run
  ${PROJECT_SOURCE_DIR}/examples/transfer_burn_search.deck -o ${run_dir}/transfer_burn_search)
openpost_cli_test(run_example_hohmann_transfer_search 0 "search converged" run
  ${PROJECT_SOURCE_DIR}/examples/hohmann_transfer_search.deck -o ${run_dir}/hohmann_transfer_search)
openpost_cli_test(run_example_hohmann_decomposition 0 "search converged" run
  ${PROJECT_SOURCE_DIR}/examples/hohmann_decomposition.deck -o ${run_dir}/hohmann_decomposition)
# The summary gives a varying target (TGTVAR) at its final value, not the deck's start.
openpost_output_file_test(run_example_hohmann_decomposition_summary ${run_dir}/hohmann_decomposition/summary.json
  "\"variable\": \"ALTA\\[m\\]\",\n *\"event\": 2.0,\n *\"type\": \"=\",\n *\"value\": 357860[0-9.]*,\n *\"target\": 357860[0-9.]*,\n")
set_tests_properties(app.run_example_hohmann_decomposition PROPERTIES FIXTURES_SETUP run_hohmann_decomposition)
set_tests_properties(app.run_example_hohmann_decomposition_summary PROPERTIES FIXTURES_REQUIRED run_hohmann_decomposition)
openpost_cli_test(run_example_goddard_rocket_search 0 "search converged" run
  ${PROJECT_SOURCE_DIR}/examples/goddard_rocket_search.deck -o ${run_dir}/goddard_rocket_search)
openpost_cli_test(run_example_delta3_gto_search 0 "search converged" run
  ${PROJECT_SOURCE_DIR}/examples/delta3_gto_search.deck -o ${run_dir}/delta3_gto_search)
openpost_cli_test(run_example_min_time_climb_search 0 "search converged" run
  ${PROJECT_SOURCE_DIR}/examples/min_time_climb_search.deck -o ${run_dir}/min_time_climb_search)
openpost_cli_test(run_example_orbit_raising_search 0 "search converged" run
  ${PROJECT_SOURCE_DIR}/examples/orbit_raising_search.deck -o ${run_dir}/orbit_raising_search)
openpost_cli_test(run_example_ballistic_tracking 0 "final event 3 at t = 505.5" run
  ${PROJECT_SOURCE_DIR}/examples/ballistic_tracking.deck -o ${run_dir}/ballistic_tracking)
openpost_cli_test(run_example_circular_orbit_search 0
  "ECCEN = 0 at event 3 \\(a circular orbit\\) is targeted as its smooth components ECOSTA = 0 and ESINTA = 0.*\n +6 +3892\\.557026.*search converged"
  run ${PROJECT_SOURCE_DIR}/examples/circular_orbit_search.deck -o ${run_dir}/circular_orbit_search)
openpost_cli_test(run_example_rendezvous_search 0 "search converged" run
  ${PROJECT_SOURCE_DIR}/examples/rendezvous_search.deck -o ${run_dir}/rendezvous_search)
set(run_decks ${PROJECT_SOURCE_DIR}/tests/decks/run)
# TARGET from the command line; and a search that runs out of iterations exits 3 with its outputs.
openpost_cli_test(run_search_target 0 "search converged: every constraint is met"
  run ${run_decks}/target_apogee.deck -o ${run_dir}/target_apogee)
openpost_cli_test(run_search_not_converged 3 "search did not converge: MAXITR iterations reached"
  run ${run_decks}/target_apogee_one_iteration.deck -o ${run_dir}/target_apogee_one_iteration)
# Issue 19: trials that abort do not end a search (here SLSQP): each is a console line and a row
# of iterations.csv with its cause; --nominal flies the first guess (U = 2200 m/s, not the deck's
# 2000 m/s) as a plain run, beside the search's outputs.
openpost_cli_test(run_search_trials_abort 0
  "    1 failed: a trial point: the trajectory was aborted before event 3 \\(ALTITO there is not known\\): ALTMAX = 36000000 m reached.*search converged"
  run ${run_decks}/search_trials_abort.deck -o ${run_dir}/search_trials_abort)
openpost_output_file_test(run_search_trials_abort_iterations ${run_dir}/search_trials_abort/iterations.csv
  "^ITERATION,COST,CONSTRAINT_ERROR,ACTIVE,STEP,OPTIMIZATION_STEP,CORRECTION_STEP,TRAJECTORIES,DELV@2\\[m/s\\],FAILURE\n0,.*,2200,\n1,,,,,,,3,2491\\.[0-9]*,.a trial point: the trajectory was aborted before event 3 \\(ALTITO there is not known\\): ALTMAX = 36000000 m reached [^\n]* in the phase of event 2.\n")
set_tests_properties(app.run_search_trials_abort PROPERTIES FIXTURES_SETUP run_search_trials_abort)
set_tests_properties(app.run_search_trials_abort_iterations PROPERTIES FIXTURES_REQUIRED run_search_trials_abort)
configure_file(${run_decks}/search_trials_abort.deck ${CMAKE_CURRENT_BINARY_DIR}/nominal/search_trials_abort.deck COPYONLY)
openpost_cli_test(run_nominal 0
  "the first guess of the search \\(not searched\\)\n.*\n.*\n +2 +0\\.000000 +0 +300000 +2200\n.*outputs in .*nominal/search_trials_abort_nominal"
  run --nominal ${CMAKE_CURRENT_BINARY_DIR}/nominal/search_trials_abort.deck)
openpost_cli_test(run_nominal_resume 1 "--resume goes on with a Monte Carlo run, and --nominal flies none"
  run --nominal --resume ${run_decks}/search_trials_abort.deck)
# A model reading an output computed after it is a deck error for check and run alike, before
# anything is flown or written (scenario/flight_settings.hpp), at the table that reads it.
openpost_cli_test(check_late_output 2
  "table_reads_velocity_margin.deck:10:1: error: DVMAR cannot be read in the phase of event 1 .*\\[SIM_MODEL_READS_LATE_OUTPUT\\]\n.*: 1 error\\(s\\), 0 warning\\(s\\): nothing was run"
  check ${run_decks}/table_reads_velocity_margin.deck)
openpost_cli_test(run_late_output 2 "SIM_MODEL_READS_LATE_OUTPUT.*nothing was run, nothing was written"
  run ${run_decks}/table_reads_velocity_margin.deck -o ${run_dir}/table_reads_velocity_margin)
# Issue 18: what `run` once refused in flight (exit 4, outputs written) `check` refuses first, at
# the offending input: an input the phase's steering does not use, and a phase that only an order
# of the events other than the deck's builds (a roving event after the primary event past it).
openpost_cli_test(check_unused_steering_input 2
  "rate_option_unused_input.deck:10:46: error: WXPC is set in the group of event 2, but rate steering option 2 \\(RATOPT\\) does not take it \\[SIM_STEERING_INPUT_UNUSED\\]"
  check ${run_decks}/rate_option_unused_input.deck)
openpost_cli_test(run_unused_steering_input 2 "SIM_STEERING_INPUT_UNUSED.*nothing was run, nothing was written"
  run ${run_decks}/rate_option_unused_input.deck -o ${run_dir}/rate_option_unused_input)
openpost_cli_test(check_roving_event_phase 2
  "roving_event_laplace_zonal.deck:10:67: error: INTEG = 'LAPLACE' in the phase of event 2 .*\\[SIM_LAPLACE_NOT_COASTING\\]"
  check ${run_decks}/roving_event_laplace_zonal.deck)
# A table asked outside its range under CLAMP: the run succeeds and says how often (stderr, and
# "clamped_lookups" in summary.json).
openpost_cli_test(run_clamped_table 0
  "warning: table 'CD' was asked outside its range [0-9]+ time\\(s\\) and held its end value \\(OUTSIDE = 'CLAMP'\\)"
  run ${run_decks}/clamped_table.deck -o ${run_dir}/clamped_table)
openpost_output_file_test(run_clamped_table_summary ${run_dir}/clamped_table/summary.json
  "\"clamped_lookups\": {\n    \"CD\": [1-9][0-9]*\n  }")
set_tests_properties(app.run_clamped_table PROPERTIES FIXTURES_SETUP run_clamped_table)
set_tests_properties(app.run_clamped_table_summary PROPERTIES FIXTURES_REQUIRED run_clamped_table)
# Issue 24: -j is checked (100000 once crashed OpenMP, 4294967296 wrapped to 0), and a deck whose
# name leaves no folder of its own ("...deck" gave "..", the deck's parent) needs -o: exit 1.
openpost_cli_test(run_threads_out_of_range 1 "--threads: Value 100000 not in range 0 to 256"
  run ${run_decks}/abort_altmin.deck -j 100000 -o ${run_dir}/threads)
configure_file(${run_decks}/abort_altmin.deck ${CMAKE_CURRENT_BINARY_DIR}/escape/...deck COPYONLY)
openpost_cli_test(run_deck_name_without_folder 1 "the deck's name '.*\\.\\.\\.deck' gives no output folder of its own: give one with -o"
  run ${CMAKE_CURRENT_BINARY_DIR}/escape/...deck)
# Issue 24 defect 4: a search piped into `head` was killed by SIGPIPE (exit 141) before writing its
# files. A closed console now only drops lines: exit 0, and the files are there.
find_program(OPENPOST_BASH bash REQUIRED)
add_test(NAME app.run_search_into_closed_pipe
  COMMAND ${OPENPOST_BASH} -c "rm -rf '${run_dir}/closed_pipe' && '$<TARGET_FILE:openpost>' run '${PROJECT_SOURCE_DIR}/examples/goddard_rocket_search.deck' -o '${run_dir}/closed_pipe' | head -c 1 > /dev/null; status=\${PIPESTATUS[0]}; test \$status -eq 0 && test -s '${run_dir}/closed_pipe/summary.json' && test -s '${run_dir}/closed_pipe/iterations.csv'")
# Issue 24 defect 12: a folder given as the deck says so (it said "no $GENDAT group").
openpost_cli_test(check_folder_as_deck 2 "cannot open the deck: it is a folder, not a file" check ${run_decks})
# Issue 24 defect 12: outputs that cannot be written have their own exit status, 5 (they shared
# 4, "aborted", with the trajectory): here the folder would lie under a file.
openpost_cli_test(run_output_not_writable 5 "openpost run: the output folder cannot be written: "
  run ${run_decks}/abort_altmin.deck -o ${run_decks}/abort_altmin.deck/outputs)
# Issue 24 defect 5: bounded resources from tiny or endless decks: a stream that never ends is
# refused at 16 MiB, and a line of 200 000 commas prints 100 of its errors and the count.
openpost_cli_test(check_endless_stream 2 "the deck is larger than 16 MiB \\[DECK_TOO_LARGE\\]" check /dev/zero)
string(REPEAT "," 200000 commas)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/commas.deck "$GENDAT\n  PRNT = ${commas}\n$END\n")
openpost_cli_test(check_errors_shown_bounded 2 "\\.\\.\\. and 199900 more not shown\n[^\n]*commas.deck: 200000 error\\(s\\)"
  check ${CMAKE_CURRENT_BINARY_DIR}/commas.deck)
# Issue 24 defect 5: 300 000 empty groups took 4.8 GB: a deck has at most 10 000, and the next is
# refused where it opens; the print interval is 0 or at least 1 us (PRNC = 1e-9 wrote without end).
string(REPEAT "$TABLE $END\n" 10000 tables)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/many_groups.deck "${tables}$GENDAT $END\n")
openpost_cli_test(check_too_many_groups 2
  "many_groups.deck:10001:1: error: \\$GENDAT: the deck has more than 10000 groups: \\$GENDAT here and what follows are not read \\[DECK_TOO_MANY_GROUPS\\]"
  check ${CMAKE_CURRENT_BINARY_DIR}/many_groups.deck)
openpost_cli_test(check_print_interval_too_small 2
  "print_interval_too_small.deck:7:10: error: \\$GENDAT \\(event 1\\) / PRNC: PRNC = 1e-09 is out of range \\[OUT_OF_RANGE\\]\n *expected: a number in s, 0 or >= 1e-06 s"
  check ${bad_decks}/print_interval_too_small.deck)
# Issue 24 defect 3: a string that is not UTF-8 is refused at its byte; a deck file named in
# Latin-1 is flown, with a warning, and its summary.json is written.
openpost_cli_test(check_string_not_utf8 2
  "string_not_utf8.deck:5:15: error: \\$GENDAT / CDT\\(2\\): string 'CD\\\\xFF' is not UTF-8 text \\(byte 0xFF\\) \\[SYNTAX_STRING_NOT_UTF8\\]"
  check ${PROJECT_SOURCE_DIR}/tests/decks/bad/syntax/string_not_utf8.deck)
add_test(NAME app.run_deck_path_not_utf8
  COMMAND ${OPENPOST_BASH} -c "d='${run_dir}/latin1' && deck=\"$d/caf$(printf '\\351').deck\" && rm -rf \"$d\" && mkdir -p \"$d\" && cp '${example}' \"$deck\" && '$<TARGET_FILE:openpost>' run \"$deck\" -o \"$d/out\" 2> \"$d/err\" && grep -q 'warning: the deck.s path is not UTF-8.*\\[DECK_PATH_NOT_UTF8\\]' \"$d/err\" && grep -q '\"status\": \"done\"' \"$d/out/summary.json\"")
# Issue 24 defect 8: a state past any physical bound stops the flight with its cause (exit 4).
openpost_cli_test(run_through_the_planet 4 "at t = 300 s: the state left every physical bound \\(its distance from the planet's centre is [0-9.]+ m, less than half the polar radius\\)"
  run ${run_decks}/through_the_planet.deck -o ${run_dir}/through_the_planet)
# Issue 24 defect 12: an output folder that is a symbolic link to nothing says so (exit 1).
file(CREATE_LINK ${CMAKE_CURRENT_BINARY_DIR}/no_such_target ${CMAKE_CURRENT_BINARY_DIR}/dangling_output SYMBOLIC)
openpost_cli_test(run_output_dangling_link 1 "the output folder '.*dangling_output' is a symbolic link to nothing"
  run ${run_decks}/abort_altmin.deck -o ${CMAKE_CURRENT_BINARY_DIR}/dangling_output)
openpost_cli_test(run_abort 4 "trajectory aborted: ALTMIN = 100 m reached \\(ALTITO = [0-9.]+ m\\)"
  run ${run_decks}/abort_altmin.deck -o ${run_dir}/abort)
# A message speaks the deck's units: ALTMIN = 300 ft in an ENGLISH deck (issue 18: it said -1524 for -5000 ft).
openpost_cli_test(run_abort_english 4 "trajectory aborted: ALTMIN = 300 ft reached \\(ALTITO = [0-9.]+ ft\\)"
  run ${run_decks}/abort_altmin_english.deck -o ${run_dir}/abort_english)
openpost_cli_test(run_failure 4 "trajectory aborted: the trajectory stopped in the phase of event 1 at t = 1.5 s: table 'CD': argument MACH"
  run ${run_decks}/failure_table_range.deck -o ${run_dir}/failure)
# An atmosphere asked below its floor under ATMOUT = 'ERROR' stops the flight as a table under
# OUTSIDE = 'ERROR' does (issue 18): the 1976 model's floor is -5 km, crossed after 14 s.
openpost_cli_test(run_atmosphere_floor_error 4
  "trajectory aborted: the trajectory stopped in the phase of event 1 at t = 14 s: atmosphere 'US1976': altitude ALTITO = -500[0-9.]* m is outside the model's range \\[-5000, inf\\] m \\(ATMOUT = 'ERROR'\\)"
  run ${run_decks}/atmosphere_floor_error.deck -o ${run_dir}/atmosphere_floor_error)
# Under ATMOUT = 'CLAMP' (the default) the run succeeds and warns how often the floor held (issue 18:
# a sphere flown far below -5 km once exited 0 in silence, extrapolated to 999 degR).
openpost_cli_test(run_atmosphere_floor_clamp 0
  "warning: atmosphere 'US1976' was asked outside its range [0-9]+ time\\(s\\) and held its end value \\(ATMOUT = 'CLAMP'\\)"
  run ${run_decks}/atmosphere_floor_clamp.deck -o ${run_dir}/atmosphere_floor_clamp)
# The decks fuzzing once failed on (tests/fuzz/crashes/, tests/fuzz/CMakeLists.txt): `run` ends
# each with an exit status of its own (0 done, 2 deck error, 3 not converged, 4 aborted), not a crash.
file(GLOB fuzz_crash_decks CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fuzz/crashes/*.deck)
foreach(deck IN LISTS fuzz_crash_decks)
  get_filename_component(name ${deck} NAME_WE)
  add_test(NAME app.fuzz_crash_${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:openpost>;run;${deck};-o;${run_dir}/fuzz_crashes/${name}"
            "-DEXPECT_STATUS=0;2;3;4" -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
endforeach()
openpost_cli_test(vars_all 0 "ALTITO +m \\| ft +position +altitude above the oblate surface" vars)
openpost_cli_test(vars_word 0 "^NAME[^\n]*\nDYNP [^\n]*dynamic pressure[^\n]*\n$" vars DYNP)
openpost_cli_test(vars_no_match 1 "no variable matches 'ALTTIO'; did you mean 'ALTITO'" vars ALTTIO)
openpost_cli_test(missing_deck_is_a_deck_error 2 "no_such.deck: error: cannot open the deck: No such file" check no_such.deck)
openpost_cli_test(no_subcommand_is_a_usage_error 1 "subcommand")
openpost_cli_test(unknown_option_is_a_usage_error 1 "--frobnicate" check --frobnicate x.deck)

# The generated reference pages in docs/ match what the program's tables say.
add_test(NAME docs.up_to_date
  COMMAND ${CMAKE_COMMAND} -DDOCGEN=$<TARGET_FILE:openpost_docgen> -DSOURCE_DOCS=${PROJECT_SOURCE_DIR}/docs
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/generated_docs -P ${PROJECT_SOURCE_DIR}/tools/check_docs.cmake)
# Issue 24 defects 2 and 11: an interrupted run (SIGINT, SIGTERM) publishes what it has with status
# "interrupted" and exits 128 + the signal; runs killed at random instants, two runs into one
# folder and a full disk leave the output folder with one run's whole set, never a mix
# (tests/tools/run_faults.sh; the unit tests in tests/unit/output/output_folder_test.cpp kill at
# each step of publishing).
foreach(fault interrupt_trajectory interrupt_search kill_any_time concurrent_runs full_disk)
  add_test(NAME app.fault_${fault}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_faults.sh $<TARGET_FILE:openpost> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/faults/${fault} ${fault})
  set_tests_properties(app.fault_${fault} PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "${fault}: passed")
endforeach()
# Issue 20: Monte Carlo runs are the same on any thread count, and a killed or interrupted run
# resumed with --resume ends with one uninterrupted run's files (tests/tools/monte_runs.sh).
foreach(monte_case threads kill_resume interrupt_resume)
  add_test(NAME app.monte_${monte_case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/monte_runs.sh $<TARGET_FILE:openpost> ${run_decks}/ballistic_footprint_4000.deck
            ${CMAKE_CURRENT_BINARY_DIR}/monte/${monte_case} ${monte_case})
  set_tests_properties(app.monte_${monte_case} PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "${monte_case}: passed")
endforeach()
# ... and on any number of MPI ranks (the build has MPI when OpenMPI is installed; CI installs it).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_test(NAME app.monte_mpi_ranks
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/monte_runs.sh $<TARGET_FILE:openpost> ${run_decks}/ballistic_footprint_4000.deck
            ${CMAKE_CURRENT_BINARY_DIR}/monte/mpi_ranks mpi_ranks ${MPIEXEC_EXECUTABLE})
  set_tests_properties(app.monte_mpi_ranks PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "mpi_ranks: passed"
    # Under the asan preset: OpenMPI's plugins leave allocations past MPI_Finalize and are unloaded
    # before LeakSanitizer looks (no library name to suppress them by); the leak check of the same
    # Monte Carlo code in one process is app.monte_threads'.
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
else()
  message(WARNING "openpost: no MPI (apt-get install libopenmpi-dev openmpi-bin): app.monte_mpi_ranks is not built")
endif()
# The Monte Carlo examples run from the command line: a dispersed footprint and a sweep.
openpost_cli_test(run_example_ballistic_dispersion 0 "1000 of 1000 samples flown: 1000 done" run
  ${PROJECT_SOURCE_DIR}/examples/ballistic_dispersion.deck -o ${run_dir}/ballistic_dispersion)
openpost_cli_test(run_example_ballistic_sweep 0 "45 of 45 samples flown: 45 done" run
  ${PROJECT_SOURCE_DIR}/examples/ballistic_sweep.deck -o ${run_dir}/ballistic_sweep)
