openpost_add_domain(vehicle
  SOURCES
    # aerodynamic coefficients and forces (manual Eqs. V-14 to V-21)
    coefficient_sum.cpp
    aerodynamics.cpp
  DEPENDS core math)
