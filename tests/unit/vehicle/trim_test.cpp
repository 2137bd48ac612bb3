// Static trim (manual Eqs. VI-18 to VI-26): the solver against closed forms, and the balance
// checked independently from r x F in body axes with the body reference frame's [BR] (Eq. III-11).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "openpost/math/frames.hpp"
#include "openpost/vehicle/trim.hpp"
#include "openpost/vehicle/trim_messages.hpp"
#include "table_specs.hpp"

namespace openpost::vehicle {
namespace {

using test_support::constant_spec;
using test_support::spec_from;

constexpr double kDeg = std::numbers::pi / 180.0;

EngineSettings rocket(std::size_t number, double thrust_N, Vec3 gimbal_point_R_m, bool trims, double ip = 0.0,
                      double iy = 0.0) {
  EngineSettings e;
  e.number = number;
  e.vacuum_thrust_N = thrust_N;
  e.vacuum_isp_s = 300.0;
  e.gimbal_point_R_m = gimbal_point_R_m;
  e.trims = trims;
  e.incidence_pitch_rad = ip;
  e.incidence_yaw_rad = iy;
  return e;
}

PropulsionModel engines(std::vector<EngineSettings> list) {
  Diagnostics diags;
  PropulsionSettings settings;
  settings.engines = std::move(list);
  std::optional<PropulsionModel> model = make_propulsion(settings, diags);
  EXPECT_FALSE(diags.has_errors());
  return *model;
}

AerodynamicsModel aerodynamics(std::vector<math::TableSpec> cd, std::vector<math::TableSpec> cl,
                               std::vector<math::TableSpec> cy, double area_m2 = 2.0, double length_m = 3.0) {
  Diagnostics diags;
  AerodynamicsSettings settings;
  settings.form = AeroForm::lift_drag;
  settings.reference_area_m2 = area_m2;
  settings.reference_length_m = length_m;
  settings.drag_or_axial = std::move(cd);
  settings.lift_or_normal = std::move(cl);
  settings.side = std::move(cy);
  std::optional<AerodynamicsModel> model = make_aerodynamics(settings, diags);
  EXPECT_FALSE(diags.has_errors());
  return *model;
}

TrimModel build(const TrimSettings& settings, const AerodynamicsModel& aero, const PropulsionModel& propulsion) {
  Diagnostics diags;
  std::optional<TrimModel> model = make_trim(settings, aero, propulsion, diags);
  for (const Diagnostic& d : diags.items()) ADD_FAILURE() << format_diagnostic(d);
  return *model;
}

// A flight condition of dynamic pressure q and angle of attack alpha, in vacuum (thrust = TVAC).
TrimConditions at(double q_Pa, double alpha_rad = 0.0) {
  return {.dynamic_pressure_Pa = q_Pa, .alpha_rad = alpha_rad, .pressure_Pa = 0.0, .temperature_K = 0.0, .throttle = {}};
}

// The values a trim reads: the table arguments used below.
VariableValues flight_values() {
  VariableValues values;
  values[variable_id("MACH")] = 2.0;
  values[variable_id("ALPHA")] = 0.0;
  values[variable_id("WEIGHT")] = 1.0e5;
  return values;
}

// The body-axis moment about the c.g. of a force F_B acting at the point p_R (frame R), r x F.
Vec3 moment_B(const Vec3& p_R, const Vec3& cg_R, const Vec3& F_B) { return (math::make_C_BR() * (p_R - cg_R)).cross(F_B); }

TEST(Trim, OneEngineBalancesAConstantAerodynamicMomentExactly) {
  // No aerodynamic force, C_M = -0.5 with q S l = 1e5 * 2 * 3: A_MP = -3e5 N m. One trimming engine
  // of 1e6 N on the c.g.'s z, 12 m aft: T_M2P = T (cos i_p 0 - sin i_p (-12)) (Eq. VI-21), so
  // 0 = A_MP + 12 T sin i_p gives i_p = asin(3e5 / 1.2e7) exactly (no small-angle error remains).
  const PropulsionModel propulsion = engines({rocket(1, 1.0e6, Vec3(20.0, 0.0, 1.0), true)});
  const AerodynamicsModel aero = aerodynamics({}, {}, {});
  TrimSettings settings;
  settings.planes = TrimPlanes::pitch;
  settings.cg_R_m = {8.0, 0.0, 1.0};
  settings.pitch_moment_tables = {constant_spec("CM0", "MACH", -0.5)};
  const TrimModel model = build(settings, aero, propulsion);
  VariableValues values = flight_values();
  const TrimResult r = solve_trim(model, aero, propulsion, at(1.0e5), values);
  // Newton's iteration converges quadratically, at worst to the 1e-10 moment tolerance (6e-5 N m
  // of the terms' 6e5, i.e. 5e-12 rad on 1.2e7 N m/rad); 1e-11 rad allows for it.
  EXPECT_NEAR(r.pitch_rad, std::asin(3.0e5 / 1.2e7), 1e-11);
  EXPECT_DOUBLE_EQ(r.cm, -0.5);
  EXPECT_DOUBLE_EQ(r.pitch.aero_N_m, -3.0e5);
  EXPECT_NEAR(r.pitch.trimming_N_m, 3.0e5, 1e-4);
  EXPECT_EQ(r.pitch.nontrimming_N_m, 0.0);
  EXPECT_EQ(r.yaw_rad, 0.0);
  EXPECT_LE(r.iterations, 5u);
  // The propulsion flies the engine at the trim angle: Eq. V-13's direction.
  const PropulsionOutput thrust = evaluate_propulsion(propulsion, values, 0.0, 0.0, r.gimbal(model));
  EXPECT_NEAR(thrust.force_B_N.z(), 1.0e6 * std::sin(r.pitch_rad), 1e-6);
}

TEST(Trim, FirstIterateIsTheSmallAngleSolution) {
  // A moment so small that sin i_p = i_p to 1e-17: the first step (from zero) solves it, one iteration.
  const PropulsionModel propulsion = engines({rocket(1, 1.0e6, Vec3(20.0, 0.0, 1.0), true)});
  const AerodynamicsModel aero = aerodynamics({}, {}, {});
  TrimSettings settings;
  settings.planes = TrimPlanes::pitch;
  settings.cg_R_m = {8.0, 0.0, 1.0};
  settings.pitch_moment_tables = {constant_spec("CM0", "MACH", -1.0e-6)};
  VariableValues values = flight_values();
  const TrimResult r =
      solve_trim(build(settings, aero, propulsion), aero, propulsion, at(1.0e5), values);
  EXPECT_EQ(r.iterations, 1u);
  EXPECT_NEAR(r.pitch_rad, 0.6 / 1.2e7, 1e-20);
}

TEST(Trim, BothPlanesBalanceRxFAboutTheCentreOfGravity) {
  // A general case: three engines (two trimming, one off-axis non-trimming with its own incidence),
  // drag, lift and side force acting at a reference point off the c.g., C_M and C_n, and the c.g.
  // from a table of WEIGHT. The moments are recomputed here from r x F in body axes and must vanish
  // to the tolerance: |M| <= 1e-10 of the terms (~1e6 N m), so 1e-3 N m.
  const PropulsionModel propulsion =
      engines({rocket(1, 8.0e5, Vec3(25.0, 1.5, -0.5), true), rocket(2, 8.0e5, Vec3(25.0, -1.5, 0.8), true),
               rocket(3, 2.0e5, Vec3(24.0, 0.0, 2.0), false, 2.0 * kDeg, -1.0 * kDeg)});
  const AerodynamicsModel aero = aerodynamics({constant_spec("CD", "MACH", 0.3)}, {constant_spec("CL", "MACH", 0.8)},
                                              {constant_spec("CY", "MACH", 0.05)});
  TrimSettings settings;
  settings.planes = TrimPlanes::both;
  settings.cg_tables = {spec_from<1>("XCG", {"WEIGHT"}, {{0.0, 2.0e5}}, [](const auto& w) { return 10.0 + 2e-5 * w[0]; }),
                        std::nullopt, std::nullopt};
  settings.cg_R_m = {std::nullopt, 0.1, 0.2};
  settings.aero_reference_R_m = Vec3(9.0, 0.0, 0.5);
  settings.pitch_moment_tables = {constant_spec("CM", "MACH", 0.02)};
  settings.yaw_moment_tables = {constant_spec("CN", "MACH", -0.01)};
  const TrimModel model = build(settings, aero, propulsion);
  VariableValues values = flight_values();
  const double q = 2.0e4, alpha = 4.0 * kDeg;
  values[variable_id("ALPHA")] = alpha;
  const TrimResult r = solve_trim(model, aero, propulsion, at(q, alpha), values);

  const Vec3 cg(12.0, 0.1, 0.2);  // XCG from the table at WEIGHT = 1e5
  EXPECT_NEAR((r.cg_R_m - cg).norm(), 0.0, 1e-14);
  Vec3 M = Vec3::Zero();
  for (const Engine& e : propulsion.engines) {
    const double ip = e.trims ? r.pitch_rad : e.incidence_pitch_rad, iy = e.trims ? r.yaw_rad : e.incidence_yaw_rad;
    M += moment_B(e.gimbal_point_R_m, cg, e.vacuum_thrust_N * thrust_direction_B(ip, iy));
  }
  const AeroForces f = aerodynamic_forces(aero, values, q, alpha);
  M += moment_B(settings.aero_reference_R_m, cg, f.force_B_N);
  M += q * 2.0 * 3.0 * Vec3(0.0, 0.02, -0.01);  // the pure moments q S l (C_l, C_M, C_n)
  EXPECT_LT(std::abs(M.y()), 1e-3);
  EXPECT_LT(std::abs(M.z()), 1e-3);
  // The angles are not trivially zero (~0.3 and ~0.6 deg by hand), and the moment terms are those r x F splits into.
  EXPECT_GT(std::abs(r.pitch_rad), 1e-3);
  EXPECT_GT(std::abs(r.yaw_rad), 1e-3);
  EXPECT_NEAR(r.pitch.total_N_m(), 0.0, 1e-3);
  EXPECT_NEAR(r.yaw.total_N_m(), 0.0, 1e-3);
  const Vec3 aero_M = moment_B(settings.aero_reference_R_m, cg, f.force_B_N) + q * 6.0 * Vec3(0.0, 0.02, -0.01);
  EXPECT_NEAR(r.pitch.aero_N_m, aero_M.y(), 1e-8);
  EXPECT_NEAR(r.yaw.aero_N_m, aero_M.z(), 1e-8);
  const Engine& fixed = propulsion.engines[2];
  const Vec3 fixed_M = moment_B(fixed.gimbal_point_R_m, cg, fixed.vacuum_thrust_N * fixed.direction_B);
  EXPECT_NEAR(r.pitch.nontrimming_N_m, fixed_M.y(), 1e-8);
  EXPECT_NEAR(r.yaw.nontrimming_N_m, fixed_M.z(), 1e-8);
}

TEST(Trim, FlapTrimOfALinearMomentTableIsExact) {
  // C_M = 0.04 - 0.5 DELFP and C_L = 0.3 + 0.2 DELFP (linear tables), C_D = 0.1, at alpha = 0
  // (C_N = C_L, C_A = C_D); c.g. 0.4 m aft of the reference, 0.1 m above; plus a non-trimming
  // engine of 1e4 N whose gimbal point is 0.2 m below the c.g. The balance is linear in DELFP:
  //   q S [l (0.04 - 0.5 d) + (0.3 + 0.2 d) 0.4 - 0.1 * 0.1] + T (0.2) = 0   (Eqs. VI-19, VI-20).
  const PropulsionModel propulsion = engines({rocket(1, 1.0e4, Vec3(15.0, 0.0, 0.0), false)});
  const auto linear = [](std::string name, double a, double b) {
    return spec_from<1>(std::move(name), {"DELFP"}, {{-0.5, 0.5}}, [=](const auto& d) { return a + b * d[0]; });
  };
  const AerodynamicsModel aero = aerodynamics({constant_spec("CD", "MACH", 0.1)}, {linear("CL", 0.3, 0.2)}, {});
  TrimSettings settings;
  settings.planes = TrimPlanes::pitch;
  settings.mode = TrimMode::flaps;
  settings.cg_R_m = {10.4, 0.0, 0.2};
  settings.aero_reference_R_m = Vec3(10.0, 0.0, 0.1);
  settings.pitch_moment_tables = {linear("CM", 0.04, -0.5)};
  const TrimModel model = build(settings, aero, propulsion);
  VariableValues values = flight_values();
  const double q = 5.0e3, qS = q * 2.0, l = 3.0;
  const TrimResult r = solve_trim(model, aero, propulsion, at(q), values);
  const double constant = qS * (l * 0.04 + 0.3 * 0.4 - 0.1 * 0.1) + 1.0e4 * 0.2;
  const double slope = qS * (-0.5 * l + 0.2 * 0.4);
  // Central differences of linear tables are exact but for rounding (~1e-12 N m over 2e-6 rad), so
  // the first step lands within the tolerance: |M| <= 1e-10 times the terms' magnitudes
  // (q S (|l C_M| + |C_N Dx| + |C_A Dz|) + |T_M1P| ~ 6.9e3 N m at the trim), i.e. the deflection
  // within that over |slope|.
  EXPECT_NEAR(r.pitch_rad, -constant / slope, 1e-10 * 7.0e3 / std::abs(slope));
  EXPECT_EQ(values[kPitchFlap], r.pitch_rad);  // left for the force tables
  EXPECT_EQ(values[kYawFlap], 0.0);
  EXPECT_NEAR(r.cm, 0.04 - 0.5 * r.pitch_rad, 1e-15);
  EXPECT_NEAR(r.pitch.nontrimming_N_m, 2.0e3, 1e-9);
  EXPECT_EQ(r.gimbal(model).pitch_rad, std::nullopt);
}

TEST(Trim, BeyondTheGimbalLimitIsAnErrorNamingPlaneResidualAndLimit) {
  // At q = 1e6 Pa, A_MP = -3e6 N m: the exact trim is asin(0.25) = 14.48 deg; with TRIMLP = 5 deg
  // the iteration stops at the limit, where the residual is -3e6 + 1.2e7 sin(5 deg) N m.
  const PropulsionModel propulsion = engines({rocket(1, 1.0e6, Vec3(20.0, 0.0, 1.0), true)});
  const AerodynamicsModel aero = aerodynamics({}, {}, {});
  TrimSettings settings;
  settings.planes = TrimPlanes::pitch;
  settings.cg_R_m = {8.0, 0.0, 1.0};
  settings.pitch_limit_rad = 5.0 * kDeg;
  settings.pitch_moment_tables = {constant_spec("CM0", "MACH", -0.5)};
  const TrimModel model = build(settings, aero, propulsion);
  VariableValues values = flight_values();
  try {
    (void)solve_trim(model, aero, propulsion, at(1.0e6), values);
    FAIL() << "no error";
  } catch (const DiagnosticError& e) {
    const double residual = -3.0e6 + 1.2e7 * std::sin(5.0 * kDeg);
    EXPECT_EQ(e.diagnostic().id, "TRIM_LIMIT_REACHED");
    EXPECT_NE(e.diagnostic().message.find("static trim in pitch failed"), std::string::npos) << e.what();
    EXPECT_NE(e.diagnostic().message.find(fmt::format("{:.6g} N m", residual)), std::string::npos) << e.what();
    EXPECT_NE(e.diagnostic().message.find("at its limit 5 deg"), std::string::npos) << e.what();
  }
}

TEST(Trim, ZeroThrustHasNoAuthority) {
  const PropulsionModel propulsion = engines({rocket(1, 0.0, Vec3(20.0, 0.0, 1.0), true)});
  const AerodynamicsModel aero = aerodynamics({}, {}, {});
  TrimSettings settings;
  settings.planes = TrimPlanes::pitch;
  settings.cg_R_m = {8.0, 0.0, 1.0};
  settings.pitch_moment_tables = {constant_spec("CM0", "MACH", -0.5)};
  VariableValues values = flight_values();
  try {
    (void)solve_trim(build(settings, aero, propulsion), aero, propulsion, at(1.0e5), values);
    FAIL() << "no error";
  } catch (const DiagnosticError& e) {
    EXPECT_EQ(e.diagnostic().id, "TRIM_NO_AUTHORITY") << e.what();
  }
}

TEST(Trim, BuildReportsMissingPieces) {
  const AerodynamicsModel aero = aerodynamics({}, {}, {});
  const PropulsionModel fixed_engine = engines({rocket(1, 1.0e6, Vec3(20.0, 0.0, 0.0), false)});
  const auto ids = [&](const TrimSettings& s, const PropulsionModel& p) {
    Diagnostics diags;
    EXPECT_FALSE(make_trim(s, aero, p, diags).has_value());
    std::vector<std::string> found;
    for (const Diagnostic& d : diags.items()) found.push_back(d.id);
    return found;
  };
  TrimSettings settings;
  settings.planes = TrimPlanes::yaw;
  settings.cg_R_m = {8.0, std::nullopt, std::nullopt};
  EXPECT_EQ(ids(settings, fixed_engine), std::vector<std::string>{"TRIM_NO_TRIMMING_ENGINE"});
  settings.cg_R_m = {};
  EXPECT_EQ(ids(settings, fixed_engine), (std::vector<std::string>{"TRIM_GEOMETRY_MISSING"}));
  settings.cg_R_m = {8.0, std::nullopt, std::nullopt};
  settings.mode = TrimMode::flaps;
  settings.yaw_moment_tables = {constant_spec("CN", "MACH", 0.0)};  // takes no DELFY
  EXPECT_EQ(ids(settings, fixed_engine), std::vector<std::string>{"TRIM_DEFLECTION_UNUSED"});
  settings.yaw_moment_tables = {constant_spec("CN", "TMZB", 0.0)};
  EXPECT_EQ(ids(settings, fixed_engine), (std::vector<std::string>{"TRIM_DEFLECTION_UNUSED", "TRIM_TABLE_READS_TRIM"}));
  settings.yaw_moment_tables = {constant_spec("CN", "DELFY", 0.0)};
  settings.yaw_limit_rad = 0.0;
  EXPECT_EQ(ids(settings, fixed_engine), std::vector<std::string>{"TRIM_SETTING_INVALID"});
  // TRIM = 'NONE' checks nothing.
  Diagnostics diags;
  EXPECT_TRUE(make_trim({}, aero, fixed_engine, diags).has_value());
  EXPECT_TRUE(diags.empty());
}

}  // namespace
}  // namespace openpost::vehicle
