openpost_add_unit_tests(vehicle
  # aerodynamics (manual Eqs. V-14 to V-21)
  coefficient_sum_test.cpp
  aerodynamics_test.cpp
  # rocket and jet engines (manual Eqs. V-6 to V-13)
  propulsion_test.cpp
  # aerodynamic heating (manual Eqs. V-23 to V-39)
  heating_test.cpp
  # static trim (manual Eqs. VI-18 to VI-26)
  trim_test.cpp
  # the tables' clamped look-ups, by name
  clamp_counts_test.cpp
)
