openpost_add_unit_tests(sim
  # the Kepler problem through the engine: invariants and the integrators' orders
  two_body_test.cpp
  # event location, simultaneous events, pseudo-aborts, failures
  events_test.cpp
  # initial conditions, carry-over, hold-down, user integrals
  phases_test.cpp
)
target_link_libraries(openpost_sim_tests PRIVATE fmt::fmt)
