openpost_add_unit_tests(dynamics
  initial_state_test.cpp
)
