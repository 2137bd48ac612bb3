openpost_add_domain(optimize
  SOURCES
    scaling.cpp
    weighted_problem.cpp
    line_search.cpp
    active_geometry.cpp
    active_set.cpp
    deflection.cpp
    ray.cpp
    pga.cpp
    penalty.cpp
    slsqp.cpp
    search.cpp
    trajectory_model.cpp
    decomposition.cpp
  DEPENDS core math events sim input scenario
  LIBS NLopt::nlopt OpenMP::OpenMP_CXX fmt::fmt)
