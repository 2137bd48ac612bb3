openpost_add_unit_tests(app SOURCES
  # a deck held in memory with overrides (what the Python package drives): read, changed, flown,
  # its Monte Carlo shares
  deck_session_test.cpp
)
target_compile_definitions(openpost_app_tests PRIVATE OPENPOST_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
