#include "initial_conditions.hpp"

#include "openpost/core/constants.hpp"
#include "openpost/dynamics/equations_of_motion.hpp"
#include "openpost/dynamics/initial_state.hpp"
#include "openpost/dynamics/state_layout.hpp"
#include "openpost/input/auxiliary_settings.hpp"
#include "openpost/input/schema.hpp"
#include "openpost/orbit/state_from_orbit.hpp"
#include "openpost/sim/messages.hpp"

namespace openpost::scenario {
namespace {

using input::input_id;
using Position = dynamics::PlanetRelativePosition;
using Velocity = dynamics::LocalHorizontalVelocity;

dynamics::PositionSpec position_spec(const input::InputSet& in) {
  if (in.has(input_id("XI")) || in.has(input_id("YI")) || in.has(input_id("ZI")))
    return dynamics::InertialPosition{Vec3(in.real(input_id("XI")).value_or(0.0), in.real(input_id("YI")).value_or(0.0),
                                           in.real(input_id("ZI")).value_or(0.0))};
  Position p;
  const bool geocentric = in.has(input_id("GCLAT"));
  p.latitude_kind = geocentric ? Position::Latitude::geocentric : Position::Latitude::geodetic;
  p.lat_rad = in.real(geocentric ? input_id("GCLAT") : input_id("GDLAT")).value_or(0.0);
  const bool inertial = in.has(input_id("LONGI"));
  p.longitude_kind = inertial ? Position::Longitude::inertial : Position::Longitude::relative;
  p.lon_rad = in.real(inertial ? input_id("LONGI") : input_id("LONG")).value_or(0.0);
  const bool radius = in.has(input_id("GCRAD"));
  p.height_kind = radius ? Position::Height::radius : Position::Height::altitude;
  p.height_m = in.real(radius ? input_id("GCRAD") : input_id("ALTITO")).value_or(0.0);
  return p;
}

std::optional<dynamics::VelocitySpec> velocity_spec(const input::InputSet& in) {
  if (in.has(input_id("VXI")) || in.has(input_id("VYI")) || in.has(input_id("VZI")))
    return dynamics::InertialVelocity{Vec3(in.real(input_id("VXI")).value_or(0.0),
                                           in.real(input_id("VYI")).value_or(0.0),
                                           in.real(input_id("VZI")).value_or(0.0))};
  struct Option {
    input::InputId speed, gamma, azimuth;
    Velocity::Reference reference;
  };
  for (const Option& o : {Option{input_id("VELI"), input_id("GAMMAI"), input_id("AZVELI"), Velocity::Reference::inertial},
                          Option{input_id("VELR"), input_id("GAMMAR"), input_id("AZVELR"), Velocity::Reference::planet_relative},
                          Option{input_id("VELA"), input_id("GAMMAA"), input_id("AZVELA"),
                                 Velocity::Reference::atmosphere_relative}})
    if (in.has(o.speed))
      return Velocity{o.reference, *in.real(o.speed), in.real(o.gamma).value_or(0.0), in.real(o.azimuth).value_or(0.0)};
  return std::nullopt;  // the orbital parameters
}

// Eqs. VI-12, VI-13: the state on the orbit of perigee and apogee altitudes above the surface
// below the perigee, whose geocentric latitude has sin phi_p = sin i sin omega.
orbit::CartesianState orbit_state(const dynamics::FlightModel& model, double perigee_altitude_m,
                                  double apogee_altitude_m, double inclination_rad, double lan_rad,
                                  double arg_perigee_rad, double true_anomaly_rad) {
  const double surface = model.spheroid.surface_radius_from_sin_lat_m(std::sin(inclination_rad) * std::sin(arg_perigee_rad));
  const orbit::OrbitSpec spec{
      .perigee_radius_m = surface + perigee_altitude_m,
      .apogee_radius_m = surface + apogee_altitude_m,
      .inclination_rad = inclination_rad,
      .lan_rad = lan_rad,
      .arg_perigee_rad = arg_perigee_rad,
      .true_anomaly_rad = true_anomaly_rad,
  };
  return orbit::state_from_orbit(spec, model.planet.mu_m3_s2);
}

// The wind at r_I relative to the planet (G frame), for the atmosphere-relative option: the
// phase's wind at the value its argument has there with the vehicle at rest on the planet.
Vec3 wind_at(const sim::PhaseSettings& setup, const Vec3& r_I) {
  const dynamics::FlightModel& model = setup.model;
  if (model.wind.calm()) return Vec3::Zero();
  std::vector<double> x(dynamics::state_size(model.integrands.size(), model.auxiliary.target_vehicle), 0.0),
      dxdt(x.size());
  dynamics::set_vector(x, dynamics::kPositionIndex, r_I);
  dynamics::set_vector(x, dynamics::kVelocityIndex, Vec3(0.0, 0.0, model.planet.rotation_rate_rad_s).cross(r_I));
  x[dynamics::kMassIndex] = 1.0;
  VariableValues values;
  dynamics::evaluate_all(model, 0.0, x, dxdt, values);
  return model.wind.wind_G(values[model.wind_argument]);
}

// The target vehicle at t = 0 (Eq. VII-37): its inertial components, or its orbit, whose apsis
// altitudes are above the surface below the perigee as the active vehicle's (Eqs. VI-12, VI-13).
orbit::CartesianState target_state(const input::TargetStart& start, const dynamics::FlightModel& model) {
  if (const auto* cartesian = std::get_if<input::TargetCartesian>(&start))
    return {.r_I_m = cartesian->r_I_m, .v_I_m_s = cartesian->v_I_m_s};
  const auto& orbit = std::get<input::TargetOrbit>(start);
  try {
    return orbit_state(model, orbit.perigee_altitude_m, orbit.apogee_altitude_m, orbit.inclination_rad,
                       orbit.lan_rad, orbit.arg_perigee_rad, orbit.true_anomaly_rad);
  } catch (const DiagnosticError& e) {
    Diagnostic d = e.diagnostic();
    d.message = "the target vehicle's orbit (ALTPT ... TRUANT): " + d.message;
    throw DiagnosticError(std::move(d));
  }
}

}  // namespace

std::vector<double> initial_state(const input::InputSet& in, const sim::PhaseSettings& setup) {
  const dynamics::FlightModel& model = setup.model;
  const double omega = model.planet.rotation_rate_rad_s;
  Vec3 r_I, v_I;
  if (const std::optional<dynamics::VelocitySpec> velocity = velocity_spec(in)) {
    r_I = dynamics::initial_position_I(position_spec(in), model.spheroid, omega, 0.0);
    v_I = dynamics::initial_velocity_I(*velocity, r_I, omega, wind_at(setup, r_I));
  } else {
    const orbit::CartesianState state = orbit_state(
        model, in.real(input_id("ALTP")).value_or(0.0), in.real(input_id("ALTA")).value_or(0.0),
        in.real(input_id("INC")).value_or(0.0), in.real_or_default(input_id("LAN")),
        in.real_or_default(input_id("ARGP")), in.real_or_default(input_id("TRUAN")));
    r_I = state.r_I_m;
    v_I = state.v_I_m_s;
  }
  std::vector<double> x(dynamics::state_size(model.integrands.size(), model.auxiliary.target_vehicle), 0.0);
  dynamics::set_vector(x, dynamics::kPositionIndex, r_I);
  dynamics::set_vector(x, dynamics::kVelocityIndex, v_I);
  const double weight_N = in.real(input_id("WGTSG")).value_or(0.0) + in.real_or_default(input_id("WPLD"));
  x[dynamics::kMassIndex] = weight_N / kStandardGravity_m_s2;
  x[dynamics::kPropellantConsumedIndex] = in.real(input_id("WPC0")).value_or(0.0);
  x[dynamics::kQuaternionIndex] = 1.0;  // the identity until a steering law sets the attitude
  if (const std::optional<input::TargetStart> target = input::target_start(in)) {
    const orbit::CartesianState state = target_state(*target, model);
    const std::size_t k = dynamics::target_index(model.integrands.size());
    dynamics::set_vector(x, k, state.r_I_m);
    dynamics::set_vector(x, k + 3, state.v_I_m_s);
  }
  return x;
}

}  // namespace openpost::scenario
