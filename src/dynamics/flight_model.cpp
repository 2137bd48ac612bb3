#include "openpost/dynamics/flight_model.hpp"

#include "openpost/math/frames.hpp"

namespace openpost::dynamics {

AerodynamicAttitude make_aerodynamic_attitude(double alpha_rad, double beta_rad, double bank_rad) {
  return AerodynamicAttitude{alpha_rad, beta_rad, bank_rad, vehicle::total_angle_of_attack_rad(alpha_rad, beta_rad),
                             math::make_C_BA(math::AerodynamicAngles{bank_rad, beta_rad, alpha_rad})};
}

}  // namespace openpost::dynamics
