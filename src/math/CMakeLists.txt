openpost_add_domain(math
  SOURCES
    # frames and attitude (manual Section III)
    frames.cpp
    quaternion.cpp
    angle_extraction.cpp
    # tables (STYLE.md P9)
    table.cpp
    variable_table.cpp
  DEPENDS core)
