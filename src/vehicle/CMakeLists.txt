openpost_add_domain(vehicle
  SOURCES
    # aerodynamic coefficients and forces (manual Eqs. V-14 to V-21)
    coefficient_sum.cpp
    aerodynamics.cpp
    # rocket and jet engines (manual Eqs. V-6 to V-13)
    propulsion.cpp
    # aerodynamic heating (manual Eqs. V-23 to V-39)
    heating_correlations.cpp
    heating.cpp
    # static trim (manual Eqs. VI-18 to VI-26)
    trim.cpp
    # the tables' clamped look-ups, collected for the end-of-run report
    clamp_counts.cpp
  DEPENDS core math)
