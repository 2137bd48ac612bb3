openpost_add_unit_tests(sim LINK openpost_scenario openpost_input SOURCES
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
  # generalized acceleration steering flown: AZB by alpha, ASM by the throttle, failures
  acceleration_steering_test.cpp
  # rate steering options 2 to 9 against the equivalent angular steering
  rate_options_test.cpp
  # aeroheating flown: heat rate, heat load against a quadrature, carry-over, English units
  heating_test.cpp
  # static trim flown: the gimbal against the closed form as the c.g. moves, the limit, deck checks
  trim_test.cpp
  # the vehicle examples of examples/: the ascent's masses and loss budget, the entry's crossrange
  examples_test.cpp
  # the auxiliary calculations flown: ranges, tracking, impact, shadow, target vehicle, attitude rates
  auxiliary_test.cpp
  # the propagators flown: Adams (CVODE), Laplace, Encke, the true-anomaly step, against RK8
  propagators_test.cpp
  # the peak variables MAX, MIN, TMAX, TMIN: closed forms, since an event, as an event's criterion
  peaks_test.cpp
  # user variables ($VARDEF): against the dictionary's, as criterion, integrand, multiplier, peak
  user_variables_test.cpp
  # issue 25: inertial aerodynamic angles, the geocentric launch frame, the symbol list's outputs
  manual_gaps_test.cpp
  # checkpoints: a resumed flight is the flight from the start, bit for bit
  checkpoint_test.cpp
)
target_link_libraries(openpost_sim_tests PRIVATE fmt::fmt)
target_compile_definitions(openpost_sim_tests PRIVATE
  OPENPOST_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  OPENPOST_REFDATA_DIR="${OPENPOST_REFDATA_DIR}"
  OPENPOST_REQUIRE_REFDATA=$<BOOL:${OPENPOST_REQUIRE_REFDATA}>)
