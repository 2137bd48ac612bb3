#include "openpost/orbit/state_from_orbit.hpp"

#include <cmath>
#include <numbers>
#include <string_view>
#include <utility>

#include "openpost/orbit/messages.hpp"

namespace openpost::orbit {

namespace {

struct NamedValue {
  std::string_view name;  // the OrbitSpec field
  double value;
};

}  // namespace

Diagnostics validate(const OrbitSpec& spec, double mu_m3_s2) {
  Diagnostics out;
  if (!(std::isfinite(mu_m3_s2) && mu_m3_s2 > 0.0)) {
    Diagnostic d = make_diagnostic(messages::mu_not_positive, mu_m3_s2);
    d.expected = "a finite value > 0";
    out.add(std::move(d));
  }
  const NamedValue all[] = {
      {"perigee_radius_m", spec.perigee_radius_m}, {"apogee_radius_m", spec.apogee_radius_m},
      {"inclination_rad", spec.inclination_rad},   {"lan_rad", spec.lan_rad},
      {"arg_perigee_rad", spec.arg_perigee_rad},   {"true_anomaly_rad", spec.true_anomaly_rad},
  };
  bool finite = true;
  for (const NamedValue& v : all) {
    if (std::isfinite(v.value)) continue;
    out.add(make_diagnostic(messages::element_not_finite, v.name, v.value));
    finite = false;
  }
  if (!finite) return out;  // the range checks below would only repeat the problem

  if (!(spec.perigee_radius_m > 0.0)) {
    Diagnostic d = make_diagnostic(messages::perigee_radius_not_positive, spec.perigee_radius_m);
    d.expected = "a perigee radius > 0";
    out.add(std::move(d));
  } else if (spec.apogee_radius_m < spec.perigee_radius_m) {
    Diagnostic d = make_diagnostic(messages::apogee_below_perigee, spec.apogee_radius_m,
                                   spec.perigee_radius_m);
    d.expected = "apogee radius >= perigee radius";
    out.add(std::move(d));
  }
  if (spec.inclination_rad < 0.0 || spec.inclination_rad > std::numbers::pi) {
    Diagnostic d = make_diagnostic(messages::inclination_out_of_range, spec.inclination_rad);
    d.expected = "0 <= inclination <= pi rad (180 deg)";
    out.add(std::move(d));
  }
  return out;
}

CartesianState state_from_orbit(const OrbitSpec& spec, double mu_m3_s2) {
  const Diagnostics problems = validate(spec, mu_m3_s2);
  if (problems.has_errors()) throw DiagnosticError(problems.items().front());

  // Eq. VI-12: a = (r_a + r_p)/2, e = (r_a - r_p)/(r_a + r_p), p = a (1 - e^2), written as
  // 2 r_a r_p / (r_a + r_p) to keep p exact for e near 1; r = p / (1 + e cos theta).
  const double ra = spec.apogee_radius_m;
  const double rp = spec.perigee_radius_m;
  const double e = (ra - rp) / (ra + rp);
  const double p = 2.0 * ra * rp / (ra + rp);
  const double theta = spec.true_anomaly_rad;
  const double r = p / (1.0 + e * std::cos(theta));

  // Eq. VI-13: u_r = [Omega]_z [i]_x [rho]_z x with rho = omega + theta (argument of vehicle); the
  // second column of the same product is u_theta, 90 deg ahead of u_r in the orbit plane.
  const double rho = spec.arg_perigee_rad + theta;
  const double cO = std::cos(spec.lan_rad), sO = std::sin(spec.lan_rad);
  const double ci = std::cos(spec.inclination_rad), si = std::sin(spec.inclination_rad);
  const double cr = std::cos(rho), sr = std::sin(rho);
  const Vec3 u_r(cO * cr - sO * ci * sr, sO * cr + cO * ci * sr, si * sr);
  const Vec3 u_theta(-cO * sr - sO * ci * cr, -sO * sr + cO * ci * cr, si * cr);

  // The manual's speed V = sqrt(mu (2/r - 1/a)) and flight-path angle gamma = cos^-1(H / (r V)),
  // positive while 0 < theta < pi, as components: V_r = V sin gamma = sqrt(mu/p) e sin theta,
  // V_theta = V cos gamma = H / r = sqrt(mu/p) (1 + e cos theta), with H = sqrt(mu p).
  const double k = std::sqrt(mu_m3_s2 / p);
  const double v_r = k * e * std::sin(theta);
  const double v_theta = k * (1.0 + e * std::cos(theta));
  return CartesianState{r * u_r, v_r * u_r + v_theta * u_theta};
}

}  // namespace openpost::orbit
