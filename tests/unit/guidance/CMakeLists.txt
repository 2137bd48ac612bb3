openpost_add_unit_tests(guidance
  # the angle laws (manual Eqs. V-62 to V-65) and the steered attitude
  channel_law_test.cpp
  steering_test.cpp
)
