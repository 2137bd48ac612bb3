openpost_add_domain(integrators
  SOURCES
    # fixed-step Runge-Kutta (manual Section VI, "Integration Methods")
    step_result.cpp
    hermite_interpolant.cpp
    # propagation-loop support
    step_guard.cpp
  DEPENDS core math)
