openpost_add_unit_tests(vehicle
  # aerodynamics (manual Eqs. V-14 to V-21)
  coefficient_sum_test.cpp
  aerodynamics_test.cpp
)
