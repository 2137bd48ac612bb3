openpost_add_domain(events
  SOURCES
    # the events of a deck and POST's monitoring rules (manual p. VI-1 to VI-4)
    event_spec.cpp
    event_schedule.cpp
    # locating a crossing (Eq. VI-1): the default tolerances and the failure message
    criterion_tolerance.cpp
    locate_failure.cpp
  DEPENDS core math)
