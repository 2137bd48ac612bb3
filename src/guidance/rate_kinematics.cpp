#include "openpost/guidance/rate_kinematics.hpp"

#include <Eigen/LU>
#include <cmath>

#include "openpost/core/diagnostic.hpp"
#include "openpost/guidance/acceleration_steering_messages.hpp"

namespace openpost::guidance {

RateKinematics aerodynamic_rate_kinematics(const math::AerodynamicAngles& angles, const Vec3& velocity_frame_rate_B) {
  const double sa = std::sin(angles.attack_rad), ca = std::cos(angles.attack_rad);
  const double sb = std::sin(angles.sideslip_rad), cb = std::cos(angles.sideslip_rad);
  RateKinematics k{.reference_rate_B = velocity_frame_rate_B, .angle_rate_axes = Mat3::Zero()};
  k.angle_rate_axes.col(0) = Vec3(0.0, 1.0, 0.0);
  k.angle_rate_axes.col(1) = Vec3(sa, 0.0, -ca);
  k.angle_rate_axes.col(2) = Vec3(ca * cb, sb, sa * cb);
  return k;
}

RateKinematics relative_rate_kinematics(const math::RelativeEulerAngles& angles, const Vec3& geographic_frame_rate_B) {
  const double sq = std::sin(angles.pitch_rad), cq = std::cos(angles.pitch_rad);
  const double sf = std::sin(angles.roll_rad), cf = std::cos(angles.roll_rad);
  RateKinematics k{.reference_rate_B = geographic_frame_rate_B, .angle_rate_axes = Mat3::Zero()};
  k.angle_rate_axes.col(0) = Vec3(-sq, sf * cq, cf * cq);
  k.angle_rate_axes.col(1) = Vec3(0.0, cf, -sf);
  k.angle_rate_axes.col(2) = Vec3(1.0, 0.0, 0.0);
  return k;
}

std::array<bool, 6> given_rates(std::size_t option) {
  switch (option) {
    case 1: return {true, true, true, false, false, false};
    case 3: return {false, true, true, false, false, true};
    case 4: return {true, false, true, true, false, false};
    case 5: return {true, true, false, false, true, false};
    case 6: return {false, false, true, true, false, true};
    case 7: return {true, false, false, true, true, false};
    case 8: return {false, true, false, false, true, true};
    default: return {false, false, false, true, true, true};  // 2 and 9
  }
}

Vec3 option_body_rates(std::size_t option, const Vec3& body_rates, const Vec3& angle_rates,
                       const RateKinematics& kinematics) {
  const std::array<bool, 6> given = given_rates(option);
  const Mat3& M = kinematics.angle_rate_axes;
  // The rows of omega = a + M theta_dot whose omega is given fix the angle rates not given:
  //   sum over unknown j of M_ij theta_dot_j = omega_i - a_i - sum over given j of M_ij theta_dot_j.
  // A square system: as many omegas given as angle rates not given.
  std::array<int, 3> rows{}, unknowns{};
  int n = 0, m = 0;
  for (int i = 0; i < 3; ++i) {
    if (given[static_cast<std::size_t>(i)]) rows[static_cast<std::size_t>(n++)] = i;
    if (!given[static_cast<std::size_t>(3 + i)]) unknowns[static_cast<std::size_t>(m++)] = i;
  }
  Vec3 theta_dot = Vec3::Zero();
  for (int j = 0; j < 3; ++j)
    if (given[static_cast<std::size_t>(3 + j)]) theta_dot[j] = angle_rates[j];
  if (m > 0) {
    using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
    using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
    Small A(m, m);
    SmallVector b(m);
    const Vec3 known = kinematics.reference_rate_B + M * theta_dot;
    for (int r = 0; r < m; ++r) {
      const int i = rows[static_cast<std::size_t>(r)];
      b[r] = body_rates[i] - known[i];
      for (int c = 0; c < m; ++c) A(r, c) = M(i, unknowns[static_cast<std::size_t>(c)]);
    }
    const Eigen::FullPivLU<Small> lu(A);
    if (!lu.isInvertible()) throw DiagnosticError(make_diagnostic(messages::rate_option_singular, option));
    const SmallVector solved = lu.solve(b);
    for (int c = 0; c < m; ++c) theta_dot[unknowns[static_cast<std::size_t>(c)]] = solved[c];
  }
  return kinematics.reference_rate_B + M * theta_dot;
}

Vec3 geographic_frame_rate_G(const Vec3& r_I, const Vec3& v_I, const Mat3& C_GI) {
  const double r = r_I.norm();
  const double tan_lat = r_I.z() / std::hypot(r_I.x(), r_I.y());
  const Vec3 v_G = C_GI * v_I;
  return {v_G.y() / r, -v_G.x() / r, -v_G.y() * tan_lat / r};
}

Vec3 velocity_frame_rate_A(const Vec3& v_G, const Vec3& v_dot_G) {
  const double h2 = v_G.x() * v_G.x() + v_G.y() * v_G.y();
  const double h = std::sqrt(h2);
  const double speed2 = h2 + v_G.z() * v_G.z();
  if (h == 0.0) return Vec3::Zero();  // a vertical velocity: the azimuth is not defined
  const double azimuth_rate = (v_G.x() * v_dot_G.y() - v_G.y() * v_dot_G.x()) / h2;
  const double h_rate = (v_G.x() * v_dot_G.x() + v_G.y() * v_dot_G.y()) / h;
  const double gamma_rate = (-h * v_dot_G.z() + v_G.z() * h_rate) / speed2;  // gamma = atan2(-v_D, h)
  const double sin_gamma = -v_G.z() / std::sqrt(speed2), cos_gamma = h / std::sqrt(speed2);
  return {-azimuth_rate * sin_gamma, gamma_rate, azimuth_rate * cos_gamma};
}

}  // namespace openpost::guidance
