#include "initial_conditions.hpp"

#include "openpost/core/constants.hpp"
#include "openpost/dynamics/equations_of_motion.hpp"
#include "openpost/dynamics/initial_state.hpp"
#include "openpost/dynamics/state_layout.hpp"
#include "openpost/input/schema.hpp"
#include "openpost/orbit/state_from_orbit.hpp"
#include "openpost/sim/messages.hpp"

namespace openpost::sim {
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

// The wind at r_I relative to the planet (G frame), for the atmosphere-relative option: the
// phase's wind at the value its argument has there with the vehicle at rest on the planet.
Vec3 wind_at(const PhaseSetup& setup, const Vec3& r_I) {
  const dynamics::FlightModel& model = setup.model;
  if (model.wind.calm()) return Vec3::Zero();
  std::vector<double> x(dynamics::state_size(model.integrands.size()), 0.0), dxdt(x.size());
  dynamics::set_vector(x, dynamics::kPositionIndex, r_I);
  dynamics::set_vector(x, dynamics::kVelocityIndex, Vec3(0.0, 0.0, model.planet.rotation_rate_rad_s).cross(r_I));
  x[dynamics::kMassIndex] = 1.0;
  VariableValues values;
  dynamics::evaluate_all(model, 0.0, x, dxdt, values);
  return model.wind.wind_G(values[model.wind_argument]);
}

}  // namespace

std::vector<double> initial_state(const input::InputSet& in, const PhaseSetup& setup) {
  const dynamics::FlightModel& model = setup.model;
  const double omega = model.planet.rotation_rate_rad_s;
  Vec3 r_I, v_I;
  if (const std::optional<dynamics::VelocitySpec> velocity = velocity_spec(in)) {
    r_I = dynamics::initial_position_I(position_spec(in), model.spheroid, omega, 0.0);
    v_I = dynamics::initial_velocity_I(*velocity, r_I, omega, wind_at(setup, r_I));
  } else {
    // Eqs. VI-12, VI-13: perigee and apogee altitudes above the surface below the perigee, whose
    // geocentric latitude has sin phi_p = sin i sin omega.
    const double inclination = in.real(input_id("INC")).value_or(0.0);
    const double argp = in.real(input_id("ARGP")).value_or(0.0);
    const double surface = model.spheroid.surface_radius_from_sin_lat_m(std::sin(inclination) * std::sin(argp));
    orbit::OrbitSpec spec;
    spec.perigee_radius_m = surface + in.real(input_id("ALTP")).value_or(0.0);
    spec.apogee_radius_m = surface + in.real(input_id("ALTA")).value_or(0.0);
    spec.inclination_rad = inclination;
    spec.lan_rad = in.real(input_id("LAN")).value_or(0.0);
    spec.arg_perigee_rad = argp;
    spec.true_anomaly_rad = in.real(input_id("TRUAN")).value_or(0.0);
    const orbit::CartesianState state = orbit::state_from_orbit(spec, model.planet.mu_m3_s2);
    r_I = state.r_I_m;
    v_I = state.v_I_m_s;
  }
  std::vector<double> x(dynamics::state_size(model.integrands.size()), 0.0);
  dynamics::set_vector(x, dynamics::kPositionIndex, r_I);
  dynamics::set_vector(x, dynamics::kVelocityIndex, v_I);
  const double weight_N = in.real(input_id("WGTSG")).value_or(0.0) + in.real(input_id("WPLD")).value_or(0.0);
  x[dynamics::kMassIndex] = weight_N / kStandardGravity_m_s2;
  x[dynamics::kPropellantConsumedIndex] = in.real(input_id("WPC0")).value_or(0.0);
  x[dynamics::kQuaternionIndex] = 1.0;  // the identity until a steering law sets the attitude
  return x;
}

}  // namespace openpost::sim
