openpost_add_unit_tests(dynamics
  initial_state_test.cpp
  # the equations of motion on models built in C++, against hand-computed accelerations
  derivative_test.cpp
  clamp_counts_test.cpp
)
