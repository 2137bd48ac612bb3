openpost_add_unit_tests(optimize
  scaling_test.cpp
  penalty_test.cpp
  pga_test.cpp
  slsqp_test.cpp
  trajectory_search_test.cpp
)
