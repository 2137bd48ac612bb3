#include "auxiliary_outputs.hpp"
#include "openpost/auxiliary/sun.hpp"
#include "openpost/math/angles.hpp"
#include "variable_groups.hpp"

namespace openpost::dynamics {

void set_sun(const FlightModel& model, VariableValues& values) {
  using namespace variable_groups;
  const auxiliary::SunGeometry& sun = model.auxiliary.sun;
  const Vec3 r_I = components(values, kPosition);
  // Eq. III-12: theta = GHA + OMEGA t, Greenwich having turned from its right ascension at t = 0.
  values[variable_id("RASGM")] =
      math::wrap_two_pi(sun.greenwich_ra_rad + model.planet.rotation_rate_rad_s * values[kTime]);
  // Eqs. VII-31, VII-32: the vernal-equinox frame is inertial, a constant turn of I about z.
  set_components(values, {variable_id("XVE"), variable_id("YVE"), variable_id("ZVE")}, sun.C_MI * r_I);
  set_components(values, {variable_id("VXVE"), variable_id("VYVE"), variable_id("VZVE")},
                 sun.C_MI * components(values, kVelocity));
  set_components(values, {variable_id("XSVE"), variable_id("YSVE"), variable_id("ZSVE")}, sun.u_sun_M);
  set_components(values, {variable_id("XSI"), variable_id("YSI"), variable_id("ZSI")}, sun.u_sun_I);
  const auxiliary::SunAngles angles = auxiliary::sun_angles(sun, body_axes_C_BI(values));
  values[variable_id("SCONE")] = angles.cone_rad;
  values[variable_id("SCLOCK")] = angles.clock_rad;
  const auxiliary::Shadow shadow = auxiliary::shadow(sun, r_I, model.auxiliary.shadow_radius_m);
  values[variable_id("AR")] = shadow.perpendicular_m;
  values[variable_id("SHADF")] = shadow.function_m;
}

}  // namespace openpost::dynamics
