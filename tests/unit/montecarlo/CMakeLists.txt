openpost_add_unit_tests(montecarlo SOURCES
  # the draws: a pure function of (SEED, i), the distributions, DISCOR, grids
  sampler_test.cpp
  # a dispersed ballistic flight against linear covariance propagation; statistics
  dispersion_test.cpp
  # the models' scale factors (ATMSCL, CDSCL, THRSCL, ...) dispersed: each multiplies its model's output
  scale_factors_test.cpp
)
target_compile_definitions(openpost_montecarlo_tests PRIVATE OPENPOST_TEST_DECKS_DIR="${PROJECT_SOURCE_DIR}/tests/decks")
