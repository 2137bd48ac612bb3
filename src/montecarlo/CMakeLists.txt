openpost_add_domain(montecarlo
  SOURCES
    sampler.cpp
    sample_flight.cpp
    runner.cpp
    statistics.cpp
  DEPENDS core math events sim input scenario optimize output
  LIBS OpenMP::OpenMP_CXX fmt::fmt)
