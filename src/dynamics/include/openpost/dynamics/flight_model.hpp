#pragma once
// Everything the equations of motion of one phase need, built once when the phase starts
// (STYLE.md P2, P3): the planet, its gravity field, atmosphere and winds, the vehicle's
// aerodynamics and attitude, the launch hold-down option and the user integrands. The phase's
// models are immutable while it is flown, so the derivative is a pure function of (t, x).

#include <memory>
#include <optional>
#include <vector>

#include "openpost/atmosphere/atmosphere.hpp"
#include "openpost/atmosphere/wind.hpp"
#include "openpost/core/linear_algebra.hpp"
#include "openpost/core/variables.hpp"
#include "openpost/planet/gravity_field.hpp"
#include "openpost/planet/planet_constants.hpp"
#include "openpost/planet/spheroid.hpp"
#include "openpost/vehicle/aerodynamics.hpp"

namespace openpost::dynamics {

// Attitude while no steering law is flown: constant aerodynamic angles (ALPHA, BETA, BNKANG), and
// the body axes they put relative to the atmosphere-relative velocity system, [AB] of Eq. III-9.
struct AerodynamicAttitude {
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
  double bank_rad = 0.0;
  double total_alpha_rad = 0.0;  // Eq. V-20
  Mat3 C_BA = Mat3::Identity();
};
[[nodiscard]] AerodynamicAttitude make_aerodynamic_attitude(double alpha_rad, double beta_rad, double bank_rad);

// Launch hold-down (HOLDDN), manual "Launch Options".
enum class HoldDown {
  none,
  vertical,    // Eq. VI-36: the vehicle stays on the pad and turns with the planet
  horizontal,  // Eqs. VI-37, VI-38: it accelerates along the local horizontal, keeping its radius
};

struct FlightModel {
  planet::PlanetConstants planet;
  planet::Spheroid spheroid;
  planet::GravityField gravity;
  std::shared_ptr<const atmosphere::Atmosphere> atmosphere;  // never null
  atmosphere::Wind wind;
  VariableId wind_argument{};  // the variable the wind tables take (ALTITO unless they name one)
  vehicle::AerodynamicsModel aerodynamics;
  AerodynamicAttitude attitude;
  HoldDown hold_down = HoldDown::none;
  std::vector<VariableId> integrands;  // INTGV(i): x[kFirstIntegralIndex + i]' = value of it
  // An integrand, a table argument or multiplier, or the wind's argument is an auxiliary output
  // (is_auxiliary_variable), so the derivative computes those too, before the air data.
  bool derivative_needs_auxiliary = false;
  double phase_start_time_s = 0.0;
  Vec3 initial_position_E_m = Vec3::Zero();  // where the flight began, planet-fixed (DPRNG1)
};

}  // namespace openpost::dynamics
