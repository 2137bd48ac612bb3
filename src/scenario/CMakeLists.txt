openpost_add_domain(scenario
  SOURCES
    # one phase's settings from the inputs in force (STYLE.md P2)
    phase_builder.cpp
    steering_builder.cpp
    acceleration_steering_builder.cpp
    trim_builder.cpp
    event_builder.cpp
    event_specs.cpp
    initial_conditions.cpp
    referenced_variables.cpp
    # the whole flight: every phase the events can start, checked before anything flies
    flight_builder.cpp
    # what the search and the outputs ask of a deck's flight
    resume_point.cpp
    print_columns.cpp
  DEPENDS core math integrators planet atmosphere vehicle guidance events orbit auxiliary dynamics sim input
  LIBS fmt::fmt)
