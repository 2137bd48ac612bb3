# libFuzzer targets (clang only): configure with the `fuzz` preset, or run scripts/fuzz. The
# libraries they link must be built with -fsanitize=fuzzer-no-link,address,undefined (the preset's
# CMAKE_CXX_FLAGS); the fuzzer executables add -fsanitize=fuzzer for libFuzzer's main.
option(OPENPOST_BUILD_FUZZERS "Build the libFuzzer targets and their bounded fuzz tests (clang)" OFF)
if(NOT OPENPOST_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "openpost: OPENPOST_BUILD_FUZZERS needs clang (libFuzzer); use the fuzz preset")
endif()

add_executable(openpost_namelist_fuzz namelist_fuzz.cpp)
target_link_libraries(openpost_namelist_fuzz PRIVATE openpost_input openpost_warnings)
target_compile_options(openpost_namelist_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(openpost_namelist_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

# A bounded run for CI on a seed corpus copied from tests/decks (good and bad decks); inputs the
# fuzzer finds are added to the copy, never to the source tree.
set(corpus ${CMAKE_CURRENT_BINARY_DIR}/namelist_corpus)
add_test(NAME fuzz.namelist_seed_corpus
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/tests/decks ${corpus})
set_tests_properties(fuzz.namelist_seed_corpus PROPERTIES FIXTURES_SETUP namelist_corpus)
add_test(NAME fuzz.namelist_60s
  COMMAND openpost_namelist_fuzz -max_total_time=60 -timeout=5 -rss_limit_mb=2048
          -dict=${CMAKE_CURRENT_SOURCE_DIR}/namelist.dict ${corpus})
set_tests_properties(fuzz.namelist_60s PROPERTIES FIXTURES_REQUIRED namelist_corpus TIMEOUT 300)
