#pragma once
// Instantaneous velocity additions at an event (manual Eqs. VI-15 to VI-17): a velocity change
// along the thrust direction - the body axes the phase's steering gives, turned by the impulse's
// incidence angles - with its propellant from the rocket equation, or the velocity change from
// the propellant given.
//   dV  = g0 Isp ln(W / (W - W_p))              (Eq. VI-15)
//   W_p = W (1 - exp(-dV / (g0 Isp)))           (Eq. VI-16)
//   V+  = V- + dV [IB] (cos i_y cos i_p, sin i_y, cos i_y sin i_p)   (Eq. VI-17)

#include <optional>
#include <span>

#include "openpost/dynamics/flight_model.hpp"

namespace openpost::dynamics {

struct ImpulseSpec {
  std::optional<double> delta_v_m_s;   // DELV
  std::optional<double> propellant_N;  // WPDELV (one of the two)
  double isp_s = 0.0;                  // ISPDV
  double incidence_pitch_rad = 0.0;    // DVINCP
  double incidence_yaw_rad = 0.0;      // DVINCY
};

struct ImpulseResult {
  double delta_v_m_s = 0.0;
  double propellant_N = 0.0;
};

// Applies the impulse to x at time t with the phase's model: velocity, mass, propellant consumed,
// and the velocity-loss integrals (the impulse adds dV to VIDEAL, and what of it does not change
// the speed along the loss frame to the thrust-vector loss, so the budget of Eq. VII-28 still adds
// up). The caller has checked that a propellant given is less than the vehicle's weight.
ImpulseResult apply_impulse(const FlightModel& model, double t, std::span<double> x, const ImpulseSpec& spec);

}  // namespace openpost::dynamics
