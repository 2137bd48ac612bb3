openpost_add_domain(optimize
  SOURCES
    scaling.cpp
    weighted_problem.cpp
    slsqp.cpp
    trajectory_model.cpp
  DEPENDS core math events sim input
  LIBS NLopt::nlopt fmt::fmt)
