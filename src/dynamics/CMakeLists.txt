openpost_add_domain(dynamics
  SOURCES
    initial_state.cpp
    # the equations of motion and the auxiliary outputs (Eqs. VI-2, VI-3, VI-36 to VI-38, VII-1, VII-2, VII-7)
    flight_model.cpp
    equations_of_motion.cpp
    auxiliary.cpp
  DEPENDS core math planet atmosphere vehicle orbit)
