openpost_add_unit_tests(scenario
  # deck and hand-built settings fly alike; the phase graph of secondary and roving events
  flight_settings_test.cpp
  # check accepts a deck -> its flight reports no deck error (the corpus and the examples)
  check_property_test.cpp
)
target_compile_definitions(openpost_scenario_tests PRIVATE
  OPENPOST_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  OPENPOST_TEST_DECKS_DIR="${PROJECT_SOURCE_DIR}/tests/decks")
