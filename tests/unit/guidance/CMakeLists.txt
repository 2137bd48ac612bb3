openpost_add_unit_tests(guidance
  # the angle laws (manual Eqs. V-62 to V-65) and the steered attitude
  channel_law_test.cpp
  steering_test.cpp
  # generalized acceleration steering's Newton solution (Eq. V-66)
  acceleration_steering_test.cpp
  # the kinematics of rate steering options 2 to 9 (Eqs. V-46 to V-61)
  rate_kinematics_test.cpp
)
