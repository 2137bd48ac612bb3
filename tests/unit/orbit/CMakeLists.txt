openpost_add_unit_tests(orbit
  # published examples and independent values
  conic_examples_test.cpp
  # closed forms and Kepler's equation
  conic_closed_form_test.cpp
  # circular, equatorial, rectilinear, parabolic; invalid input
  conic_degenerate_test.cpp
  # Eqs. VI-12, VI-13 and the round trips
  state_from_orbit_test.cpp
  # the variable dictionary's orbit block
  conic_variables_test.cpp
  # the apsides alone, as the conic gives them
  apsides_test.cpp
  # [0, 2 pi) outputs never print as 360 deg
  angle_wrap_test.cpp
)
