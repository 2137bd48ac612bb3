openpost_add_domain(orbit
  SOURCES
    # osculating conic of a state (Eq. VII-1)
    conic.cpp
    conic_variables.cpp
    # state from orbital parameters (Eqs. VI-12, VI-13)
    state_from_orbit.cpp
  DEPENDS core math)
