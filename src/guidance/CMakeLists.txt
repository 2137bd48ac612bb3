openpost_add_domain(guidance
  SOURCES
    # the angle laws of angular steering (manual Eqs. V-62 to V-65)
    channel_law.cpp
    # angular and rate steering (manual Eqs. V-40 to V-55)
    steering.cpp
    # generalized acceleration steering (manual Eqs. V-66 to V-68)
    acceleration_steering.cpp
    # the kinematics of rate steering options 2 to 9 (manual Eqs. V-46 to V-61)
    rate_kinematics.cpp
  DEPENDS core math)
