openpost_add_unit_tests(input
  # syntax
  namelist_test.cpp
  # schema and validation
  deck_corpus_test.cpp
  deck_reader_test.cpp
  environment_settings_test.cpp
  heating_check_test.cpp
  # --set NAME[@EVENT]=VALUE
  overrides_test.cpp
)
target_compile_definitions(openpost_input_tests PRIVATE
  OPENPOST_TEST_DECKS_DIR="${PROJECT_SOURCE_DIR}/tests/decks"
  OPENPOST_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
