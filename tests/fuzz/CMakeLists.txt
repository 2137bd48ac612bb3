# libFuzzer targets (clang only): configure with the `fuzz` preset, or run scripts/fuzz. The
# libraries they link must be built with -fsanitize=fuzzer-no-link,address,undefined (the preset's
# CMAKE_CXX_FLAGS); the fuzzer executables add -fsanitize=fuzzer for libFuzzer's main.
#   openpost_namelist_fuzz  the NAMELIST reader (input::parse_namelist)
#   openpost_check_fuzz     the whole check of `openpost check`: reader, binding, validation, flight settings
#   openpost_flight_fuzz    the check, then the flight of a valid deck, bounded in steps
option(OPENPOST_BUILD_FUZZERS "Build the libFuzzer targets and their bounded fuzz tests (clang)" OFF)
if(NOT OPENPOST_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "openpost: OPENPOST_BUILD_FUZZERS needs clang (libFuzzer); use the fuzz preset")
endif()

function(openpost_add_fuzzer name)
  add_executable(openpost_${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(openpost_${name}_fuzz PRIVATE ${ARGN} openpost_warnings)
  target_compile_options(openpost_${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(openpost_${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()
openpost_add_fuzzer(namelist openpost_input)
openpost_add_fuzzer(check openpost_scenario openpost_input)
openpost_add_fuzzer(flight openpost_scenario openpost_sim openpost_input)

# The deck fuzzers' dictionary: the syntax's words (namelist.dict), and every input, choice and
# variable name of the generated reference pages.
set(deck_dict ${CMAKE_CURRENT_BINARY_DIR}/deck.dict)
set(reference_pages ${PROJECT_SOURCE_DIR}/docs/deck-reference.md ${PROJECT_SOURCE_DIR}/docs/variables.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS namelist.dict ${reference_pages})
file(READ namelist.dict dict_text)
set(words "$SEARCH;$TABLE")
foreach(page IN LISTS reference_pages)
  file(READ ${page} page_text)
  string(REGEX MATCHALL "`'?[A-Z][A-Z0-9_]*'?`" page_words "${page_text}")
  list(TRANSFORM page_words REPLACE "`" "")
  list(APPEND words ${page_words})
endforeach()
list(REMOVE_DUPLICATES words)
list(TRANSFORM words PREPEND "\"")
list(TRANSFORM words APPEND "\"")
list(JOIN words "\n" words_text)
file(WRITE ${deck_dict} "${dict_text}# The names of docs/deck-reference.md and docs/variables.md.\n${words_text}\n")

# Bounded runs for CI, each on a seed corpus copied to the build tree (inputs the fuzzer finds are
# added to the copy, never to the source tree): tests/decks (good, bad and run decks) for the
# reader; for the check and the flight also the examples and the decks fuzzing once crashed on
# (crashes/, each also a regression test of tests/tools).
set(namelist_corpus ${CMAKE_CURRENT_BINARY_DIR}/namelist_corpus)
add_test(NAME fuzz.namelist_seed_corpus
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/tests/decks ${namelist_corpus})
set_tests_properties(fuzz.namelist_seed_corpus PROPERTIES FIXTURES_SETUP namelist_corpus)
add_test(NAME fuzz.namelist_60s
  COMMAND openpost_namelist_fuzz -max_total_time=60 -timeout=5 -rss_limit_mb=2048
          -dict=${CMAKE_CURRENT_SOURCE_DIR}/namelist.dict ${namelist_corpus})
# COST: ctest starts the longest run first, so that two jobs end the three in 120 s rather than 150 s.
set_tests_properties(fuzz.namelist_60s PROPERTIES FIXTURES_REQUIRED namelist_corpus TIMEOUT 300 COST 60)

# openpost_deck_fuzz_test(<name> <seconds> <timeout per input>): fuzz.<name>_<seconds>s.
function(openpost_deck_fuzz_test name seconds input_timeout)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus)
  add_test(NAME fuzz.${name}_seed_corpus
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/tests/decks ${PROJECT_SOURCE_DIR}/examples
            ${CMAKE_CURRENT_SOURCE_DIR}/crashes ${corpus})
  set_tests_properties(fuzz.${name}_seed_corpus PROPERTIES FIXTURES_SETUP ${name}_corpus)
  add_test(NAME fuzz.${name}_${seconds}s
    COMMAND openpost_${name}_fuzz -max_total_time=${seconds} -timeout=${input_timeout} -rss_limit_mb=2048
            -dict=${deck_dict} ${corpus})
  set_tests_properties(fuzz.${name}_${seconds}s PROPERTIES FIXTURES_REQUIRED ${name}_corpus TIMEOUT 300 COST ${seconds})
endfunction()
openpost_deck_fuzz_test(check 60 10)
openpost_deck_fuzz_test(flight 90 10)
