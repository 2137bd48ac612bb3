openpost_add_domain(sim
  SOURCES
    # one phase's models and settings from the deck (STYLE.md P2)
    phase_setup.cpp
    steering_setup.cpp
    acceleration_steering_setup.cpp
    trim_setup.cpp
    event_vehicle.cpp
    first_phase_setup.cpp
    initial_conditions.cpp
    event_specs.cpp
    referenced_variables.cpp
    phase_stepper.cpp
    phase_check.cpp
    # the propagation loop: phases, events, pseudo-aborts (manual Section VI)
    flight.cpp
    resume_point.cpp
    print_columns.cpp
  DEPENDS core math integrators planet atmosphere vehicle guidance events orbit auxiliary dynamics input
  LIBS fmt::fmt)
