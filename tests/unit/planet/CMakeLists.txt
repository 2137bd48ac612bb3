openpost_add_unit_tests(planet
  # constants and presets
  planet_constants_test.cpp
  # oblate geometry
  geodetic_test.cpp
  planet_position_test.cpp
  # gravity
  gravity_test.cpp
)
