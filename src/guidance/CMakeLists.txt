openpost_add_domain(guidance
  SOURCES
    # the angle laws of angular steering (manual Eqs. V-62 to V-65)
    channel_law.cpp
    # angular and rate steering (manual Eqs. V-40 to V-55)
    steering.cpp
  DEPENDS core math)
