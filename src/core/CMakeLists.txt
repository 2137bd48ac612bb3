openpost_add_domain(core
  SOURCES
    diagnostic.cpp
    nearest_name.cpp
    units.cpp
  LIBS Eigen3::Eigen fmt::fmt)
