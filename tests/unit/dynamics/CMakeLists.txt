openpost_add_unit_tests(dynamics
  initial_state_test.cpp
  clamp_counts_test.cpp
)
