openpost_add_unit_tests(sim
  # the Kepler problem through the engine: invariants and the integrators' orders
  two_body_test.cpp
  # event location, simultaneous events, pseudo-aborts, failures
  events_test.cpp
  # initial conditions, carry-over, hold-down, user integrals
  phases_test.cpp
  # mass properties, staging, propulsion, velocity losses
  propulsion_test.cpp
  # steering laws flown: angular, separate channels, carried terms, rate steering (docs/steering.md)
  steering_test.cpp
  # aeroheating flown: heat rate, heat load against a quadrature, carry-over, English units
  heating_test.cpp
)
target_link_libraries(openpost_sim_tests PRIVATE fmt::fmt)
